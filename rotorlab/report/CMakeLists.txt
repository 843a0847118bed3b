# Edge module: figures (gnuplot) and the HTML report from an experiment's output files (issue 6).
# It reads what io/ wrote and runs gnuplot as a child process; nothing here simulates.
rotorlab_add_module(report
  SOURCES results.cc figure_rules.cc figures.cc gnuplot.cc html.cc tables.cc report.cc
  DEPS core sim metrics experiment io config
  PUBLIC_LIBS nlohmann_json::nlohmann_json fmt::fmt)
