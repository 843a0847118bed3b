# The report module on results built in memory: CSV reading, the figure plan and its data files,
# Markdown and SVG handling, the page (issue 6). No gnuplot, no simulation; tests/cli has the
# end-to-end test with both.
rotorlab_add_test(test_report SOURCES report_test.cc DEPS report LIBS rotorlab_test_figure_data
                  LABELS unit EDGE)
