# The two commands a new user needs: `make run` and `make test`. Everything else is a convenience.
.PHONY: all setup configure build run test test-asan bench format clean

JOBS ?= $(shell nproc)
BUILD_DIR := build

all: build

setup:
	@scripts/setup

configure: setup
	@cmake --preset release >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job on its embedded default scenario: the helix with the paper's random disturbance.
run: build
	@mkdir -p results
	$(BUILD_DIR)/bin/rotorlab reproduce --overwrite --out results

test: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

test-asan: setup
	@cmake --preset asan-ubsan >/dev/null
	@cmake --build build-asan -j $(JOBS) --target rotorlab_unit_tests
	@ctest --preset asan-ubsan -j $(JOBS)

format:
	@clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf build build-dev build-asan
