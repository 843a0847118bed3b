# End-to-end tests of the CLI binary: exit codes, output files, determinism of log.csv.
rotorlab_add_test(test_cli SOURCES cli_test.cc replay_cli_test.cc exact_numbers_cli_test.cc DEPS core
                  LABELS integration)
target_compile_definitions(test_cli PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>")
add_dependencies(test_cli rotorlab)
# `rotorlab run` / `reproduce`: outputs, --jobs determinism, interrupt + --resume, bad input.
rotorlab_add_test(test_cli_experiment SOURCES experiment_cli_test.cc DEPS core LABELS integration)
target_compile_definitions(test_cli_experiment PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>")
add_dependencies(test_cli_experiment rotorlab)
# `rotorlab tune`: a detuned SMC on S7 tuned and checked on held-out seeds, its files, bad input.
rotorlab_add_test(test_cli_tune SOURCES tune_cli_test.cc DEPS core LABELS integration)
target_compile_definitions(test_cli_tune PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>")
add_dependencies(test_cli_tune rotorlab)

# `rotorlab sweep` / `merge` (issue 7): --jobs, mpirun --mpi and merged shards agree, --resume, bad
# input. mpirun comes from FindMPI (apps/rotorlab); CTest's timeout guards against a hung mpirun.
rotorlab_add_test(test_cli_sweep SOURCES sweep_cli_test.cc DEPS core LABELS integration TIMEOUT 180)
target_compile_definitions(test_cli_sweep PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>"
                                                  ROTORLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_cli_sweep rotorlab)

# `rotorlab report` / `run --report` (issue 6): figures, their data, report.html in headless
# Chromium. zlib (zlib1g-dev, scripts/setup) lets the test decode the PNGs' pixels.
find_package(ZLIB REQUIRED)
rotorlab_add_test(test_cli_report SOURCES report_cli_test.cc DEPS core LIBS rotorlab_test_figure_data
                  LABELS integration)
target_compile_definitions(test_cli_report PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>")
if(ZLIB_FOUND)
  target_compile_definitions(test_cli_report PRIVATE ROTORLAB_HAVE_ZLIB)
  target_link_libraries(test_cli_report PRIVATE ZLIB::ZLIB)
endif()
add_dependencies(test_cli_report rotorlab)

# Plugins (issue 14): every command with a plugin's controller, trajectory and disturbance, the
# manifest's record of it, --resume and merge refusing a changed one, and every bad plugin.
rotorlab_add_test(test_cli_plugin SOURCES plugin_cli_test.cc DEPS core LABELS integration TIMEOUT 240)
target_compile_definitions(test_cli_plugin PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>"
                                                   ROTORLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}"
                                                   ROTORLAB_TEST_PLUGINS="${CMAKE_BINARY_DIR}/tests/plugins")
add_dependencies(test_cli_plugin rotorlab)
if(TARGET rotorlab_test_plugin)
  add_dependencies(test_cli_plugin rotorlab_test_plugin rotorlab_test_plugin_old_version
                   rotorlab_no_entry)
endif()

# The output folders rotorlab owns (issue 18): foreign folders, --overwrite, inputs, the lock,
# checked results for --resume, report and merge, stale temporaries.
rotorlab_add_test(test_cli_output_folder SOURCES output_folder_cli_test.cc DEPS core
                  LABELS integration TIMEOUT 240)
target_compile_definitions(test_cli_output_folder PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>")
add_dependencies(test_cli_output_folder rotorlab)
# Issue 18 §5, §6, §8: --jobs's maximum and a thread that cannot start (ulimit -v), memory checked
# before a run, SIGHUP, a stopped MPI rank and MPMD ranks with different arguments, a full and a
# read-only file system (unshare -rm; skipped where the machine does not allow it).
rotorlab_add_test(test_cli_reliability SOURCES reliability_cli_test.cc DEPS core LABELS integration
                  TIMEOUT 300)
target_compile_definitions(test_cli_reliability PRIVATE ROTORLAB_CLI="$<TARGET_FILE:rotorlab>"
                                                        ROTORLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(test_cli_reliability rotorlab)
