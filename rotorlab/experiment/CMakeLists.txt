# Experiments (spec §14, §15): scoring a scenario's run, executing a plan of runs on a thread pool,
# statistics across seeds, sweeps over a grid and their shards, and gain tuning over seeded batches
# (issue 7). Depends on sim, metrics and optim; no file I/O (the edge writes the results).
find_package(Threads REQUIRED)
rotorlab_add_module(experiment
  SOURCES findings.cc requirements.cc run_scoring.cc runner.cc statistics.cc summary.cc sweep.cc timing.cc
          tuning.cc
  DEPS core trajectory disturbance sim metrics optim
  PUBLIC_LIBS Threads::Threads)
