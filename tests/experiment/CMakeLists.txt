# Scoring a scenario's run: the metric context and the shipped scenarios with every preset.
rotorlab_add_test(test_experiment SOURCES run_scoring_test.cc DEPS experiment LABELS unit)
# Every shipped scenario (S0-S7) with every paper preset, whole runs; reads scenarios/.
rotorlab_add_test(test_experiment_scenarios SOURCES scenario_presets_test.cc
                  DEPS experiment config LABELS integration)
