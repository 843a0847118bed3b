# Scenario files (config) and output files (io). Tests run with the repository root as the working
# directory, so they read scenarios/, experiments/, tests/config/bad/ and docs/ directly.
rotorlab_add_test(test_config
  SOURCES scenario_reader_test.cc bad_scenario_test.cc scenario_docs_test.cc builtin_test.cc
          experiment_reader_test.cc bounded_input_test.cc
  DEPS config LABELS unit)
rotorlab_add_test(test_io
  SOURCES io_test.cc log_format_doc_test.cc experiment_writer_test.cc
  DEPS io LABELS unit EDGE)
# The inputs the fuzz targets of fuzz/ crashed with (fuzz/regressions/, docs/fuzzing.md), fed to
# their readers; not EDGE, so the sanitizer build runs them too.
rotorlab_add_test(test_fuzz_regressions SOURCES fuzz_regression_test.cc DEPS io LABELS unit)
