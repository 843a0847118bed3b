# Scoring a scenario's run (the metric context), statistics across seeds, the experiment summary,
# and sweeps (issue 7: grid parsing and expansion, shard slicing, merge checks, per-point stats).
rotorlab_add_test(test_experiment
                  SOURCES findings_test.cc requirements_test.cc run_scoring_test.cc statistics_test.cc
                          summary_test.cc
                          sweep_test.cc
                  DEPS experiment LABELS unit)
# The result files of a sweep (io): metrics.csv columns, plan.json, summary.json/md, their docs.
rotorlab_add_test(test_sweep_output SOURCES sweep_output_test.cc DEPS io LABELS unit EDGE)
# Every shipped scenario (S0-S7) with every paper preset, whole runs; reads scenarios/.
rotorlab_add_test(test_experiment_scenarios SOURCES scenario_presets_test.cc
                  DEPS experiment config LABELS integration)
# Gain tuning (issue 7): the objective expression, --param, scoring, a short search on 1 or 3
# threads, the docs; and the experiment reader's controller `file:` entries (the tuned.yaml form).
rotorlab_add_test(test_tuning SOURCES tuning_test.cc DEPS experiment io LABELS unit)
rotorlab_add_test(test_controller_file SOURCES controller_file_test.cc DEPS config LABELS unit)
