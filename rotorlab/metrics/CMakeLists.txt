# Metrics of spec §14 (M1-M8 and the extras): pure functions of a SimLog. Depends on core only.
rotorlab_add_module(metrics
  SOURCES
    metric_options.cc
    signal_ops.cc
    tracking_metrics.cc
    control_metrics.cc
    estimation_metrics.cc
    deviation.cc
    run_metrics.cc
  DEPS core)
