# Thin wrapper: install dependencies, configure, build, then do the job.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
OVERTAKE := $(BUILD_DIR)/bin/overtake
# Sanitizer and fuzz builds: clang, each in its own folder (README, "Fuzzing and sanitizers").
ASAN_DIR ?= build-asan
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
# -O1: ASan's recommended level, and a much faster build of the Eigen-heavy code than -O3.
SANITIZE_FLAGS := -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 -DCMAKE_CXX_COMPILER=clang++ \
                  -DOVERTAKE_SANITIZE=address,undefined -DBUILD_BENCHMARKS=OFF

.PHONY: all deps configure build python run test test-unit test-sanitize fuzz mutants bench reproduce clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# `import overtake` only (also part of `build`): PYTHONPATH=$(BUILD_DIR)/python (README, "From Python").
python: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target python

# The main job: a short demo experiment that prints a table and writes figures.
run: build
	@bash scripts/demo.sh $(BUILD_DIR)

# Every test: unit, cross-checks, the short SUMO integration runs and the Python module's pytest suites.
test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The fast default suite only.
test-unit: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -L unit -j $(JOBS)

# Realistic one-line bugs, one at a time in a copy under build-mutants/: each must fail `ctest -L unit`.
# MUTANTS="a b" runs some, MUTANTS_FILE=path runs one's own (scripts/mutants_file.py).
mutants: deps
	@JOBS=$(JOBS) CMAKE_FLAGS="$(CMAKE_FLAGS)" bash scripts/mutants.sh

# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (any report fails the test).
test-sanitize: deps
	@cmake -S . -B $(ASAN_DIR) $(SANITIZE_FLAGS) $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(ASAN_DIR) -j $(JOBS) --target $$(bash scripts/unit-test-targets.sh $(ASAN_DIR))
	@cd $(ASAN_DIR) && UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -L unit -j $(JOBS)

# Every libFuzzer target of fuzz/ for FUZZ_SECONDS each (no SUMO needed).
fuzz: deps
	@cmake -S . -B $(FUZZ_DIR) $(SANITIZE_FLAGS) -DOVERTAKE_FUZZ=ON -DOVERTAKE_WITH_SUMO=OFF -DBUILD_TESTING=OFF \
	  $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzzers
	@bash scripts/fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

# The paper's figures at full size (flow and penetration sweeps, 5 seeds, 1 h runs; resumable).
# REPRODUCE_FLOW / REPRODUCE_PENETRATION name other sweep files (the CI smoke's: README, "Tests").
REPRODUCE_OUT ?= out/reproduce
reproduce: build
	@bash scripts/reproduce.sh $(BUILD_DIR) $(REPRODUCE_OUT)

clean:
	@rm -rf $(BUILD_DIR) $(ASAN_DIR) $(FUZZ_DIR)
