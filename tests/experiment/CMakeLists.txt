# Scoring a scenario's run (the metric context), statistics across seeds and the experiment summary.
rotorlab_add_test(test_experiment SOURCES run_scoring_test.cc statistics_test.cc summary_test.cc
                  DEPS experiment LABELS unit)
# Every shipped scenario (S0-S7) with every paper preset, whole runs; reads scenarios/.
rotorlab_add_test(test_experiment_scenarios SOURCES scenario_presets_test.cc
                  DEPS experiment config LABELS integration)
