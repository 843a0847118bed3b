# The two commands a new user needs: `make run` and `make test`. Everything else is a convenience.
.PHONY: all setup configure build run test test-asan fuzz bench install format clean

JOBS ?= $(shell nproc)
BUILD_DIR := build

all: build

setup:
	@scripts/setup

configure: setup
	@cmake --preset release >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job (the paper's experiments, embedded in the binary). It needs only the CLI, so it
# builds that target alone, not the test executables (`make build` and `make test` build all).
run: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target rotorlab
	@mkdir -p results
	$(BUILD_DIR)/bin/rotorlab reproduce --overwrite --out results

test: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# The benchmark suite (bench/README.md; never part of build or test): the release build, the
# median of 5 repetitions into bench/results.json, then the table against issue 8's targets; then
# the Python package's benchmarks (issue 15) into bench/python_results.json, with their table.
PYTHON ?= /usr/bin/python3
bench: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target rotorlab_bench rotorlab_bench_table rotorlab rotorlab_python
	$(BUILD_DIR)/bin/rotorlab_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
	  --benchmark_out=bench/results.json --benchmark_out_format=json
	@$(BUILD_DIR)/bin/rotorlab_bench_table bench/results.json
	PYTHONPATH=$(BUILD_DIR)/python $(PYTHON) bench/bench_python.py --out bench/python_results.json

test-asan: setup
	@cmake --preset asan-ubsan >/dev/null
	@cmake --build build-asan -j $(JOBS) --target rotorlab_unit_tests
	@ctest --preset asan-ubsan -j $(JOBS)

# The libFuzzer targets of fuzz/ (docs/fuzzing.md): their own clang build (build-fuzz, the `fuzz`
# preset), then each target for FUZZ_SECONDS seconds; exits 1 when one finds a crash.
FUZZ_SECONDS ?= 30
fuzz: setup
	@cmake --preset fuzz >/dev/null
	@cmake --build build-fuzz -j $(JOBS) --target rotorlab_fuzzers
	@FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/fuzz build-fuzz

# Installs the library, headers, CLI, shipped scenarios, CMake package and pkg-config file under
# PREFIX (README "Install"): `make install PREFIX=$HOME/.local`.
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD_DIR) --prefix $(PREFIX)

format:
	@clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf build build-dev build-asan build-fuzz
