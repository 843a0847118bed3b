# The benchmark suite (issue 8, bench/README.md). The root adds this folder EXCLUDE_FROM_ALL, so
# `make build` and `make test` never build it, and nothing here is registered with ctest;
# `make bench` builds and runs it. Google Benchmark from Debian (libbenchmark-dev).
find_package(benchmark REQUIRED)

add_executable(rotorlab_bench
  bench_main.cc bench_support.cc bench_plant.cc bench_control.cc bench_estimation.cc
  bench_scenario.cc bench_sweep.cc)
target_link_libraries(rotorlab_bench PRIVATE
  rotorlab::sim rotorlab::experiment rotorlab::config rotorlab::fuzzy rotorlab::estimation
  rotorlab::dynamics fmt::fmt benchmark::benchmark)
# What the numbers were compiled with, recorded in results.json's context.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _rotorlab_bench_build_type)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_rotorlab_bench_build_type}}"
       _rotorlab_bench_cxx_flags)
target_compile_definitions(rotorlab_bench PRIVATE
  ROTORLAB_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  ROTORLAB_BENCH_CXX_FLAGS="${_rotorlab_bench_cxx_flags}")
if(ROTORLAB_BUILD_TESTS)
  # The step's allocation count (BM_S1StepAllocations) uses the tests' counting operator new,
  # which replaces the global one for this whole binary (a relaxed load per allocation).
  target_link_libraries(rotorlab_bench PRIVATE rotorlab_test_allocation_counter)
  target_compile_definitions(rotorlab_bench PRIVATE ROTORLAB_BENCH_COUNT_ALLOCATIONS=1)
endif()
rotorlab_target_defaults(rotorlab_bench)
# The memory benchmark runs the CLI as a child process.
add_dependencies(rotorlab_bench rotorlab)

# Reads results.json and prints the table against the issue's targets.
add_executable(rotorlab_bench_table bench_table.cc)
target_link_libraries(rotorlab_bench_table PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
rotorlab_target_defaults(rotorlab_bench_table)
