# Metrics (spec §14, T-X1 and T-X2 of §17.4) on hand-filled synthetic logs. Tests run with the
# repository root as the working directory, so the doc test reads docs/metrics.md directly.
rotorlab_add_test(test_metrics
  SOURCES
    signal_ops_test.cc
    tracking_metrics_test.cc
    control_metrics_test.cc
    estimation_metrics_test.cc
    deviation_test.cc
    run_metrics_test.cc
    metrics_doc_test.cc
    streaming_equivalence_test.cc
  DEPS metrics LABELS unit)
