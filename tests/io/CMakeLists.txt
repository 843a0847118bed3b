# io writers beyond the ones tests/config covers: the figure traces (issue 6). Reads docs/.
rotorlab_add_test(test_trace_writer SOURCES trace_writer_test.cc DEPS io LABELS unit EDGE)
# The output folders rotorlab owns (issue 18): lock, mark and journal, foreign folders, stale
# temporaries; the checked result.json and the manifest's file checks.
rotorlab_add_test(test_output_folder SOURCES output_folder_test.cc DEPS io metrics LABELS unit EDGE)
