# Thin wrapper: install dependencies, configure, build, then do the job.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
OVERTAKE := $(BUILD_DIR)/bin/overtake

.PHONY: all deps configure build run test test-unit mutants bench reproduce clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: a short demo experiment that prints a table and writes figures.
run: build
	@bash scripts/demo.sh $(BUILD_DIR)

# Every test: unit, cross-checks and the short SUMO integration runs.
test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The fast default suite only.
test-unit: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -L unit -j $(JOBS)

# Realistic one-line bugs, one at a time in a copy under build-mutants/: each must fail `ctest -L unit`.
mutants: deps
	@JOBS=$(JOBS) bash scripts/mutants.sh

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

# The paper's figures at full size (flow and penetration sweeps, 5 seeds, 1 h runs; resumable).
reproduce: build
	@bash scripts/reproduce.sh $(BUILD_DIR)

clean:
	@rm -rf $(BUILD_DIR)
