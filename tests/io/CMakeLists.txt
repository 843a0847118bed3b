# io writers beyond the ones tests/config covers: the figure traces (issue 6). Reads docs/.
rotorlab_add_test(test_trace_writer SOURCES trace_writer_test.cc DEPS io LABELS unit EDGE)
