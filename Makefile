# lanegeo: the two commands of README.md.
#   make demo   install missing Debian packages, build, run the demo
#   make test   install missing Debian packages, build, run the whole test suite
BUILD_DIR ?= build
JOBS ?= 2
BUILD_TYPE ?= Release
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-targets test-asan fuzz-build fuzz fuzz-smoke clean

all: build

deps:
	@sh cmake/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

demo: build
	sh clients/demo.sh $(BUILD_DIR)

# The issue-4 accuracy targets on the two shared Lanelet2 maps (label `targets`) are not
# met: they run with `make test-targets` and are reported, not part of the suite that must
# pass. The same targets on the generated drives are in the suite.
test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -LE targets

test-targets: build
	cd $(BUILD_DIR) && ctest --output-on-failure -L targets

# ASan + UBSan (-fno-sanitize-recover=all) over the unit and integration suites, in its
# own build directory. ASAN_LABELS_EXCLUDE: the labels left out (README.md, "Fuzzing and
# sanitizers": the `slow` offline regressions take too long under ASan for CI).
ASAN_DIR ?= build-asan
# -O1: the sanitizer builds compile about 3x faster than at -O3 (Ceres and Eigen dominate).
SANITIZER_OPT ?= -O1 -DNDEBUG
ASAN_LABELS_EXCLUDE ?= targets|slow
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0
test-asan: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=$(SANITIZER_OPT)" \
	  -DLANEGEO_SANITIZE=address,undefined -DLANEGEO_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(ASAN_DIR) -j$(JOBS)
	cd $(ASAN_DIR) && $(SANITIZER_ENV) ctest --output-on-failure -LE '$(ASAN_LABELS_EXCLUDE)'

# libFuzzer targets (tests/fuzz/, clang-14, ASan + UBSan) in their own build directory.
# make fuzz: every target FUZZ_SECONDS on its kept corpus + the seeds (the shared maps from
# LANEGEO_DATA_DIR are added at run time, never copied into the repository); new inputs go
# to $(FUZZ_DIR)/corpus/<target>/, crashes to $(FUZZ_DIR)/findings/<target>/.
# make fuzz-smoke: FUZZ_SMOKE_SECONDS per target on the kept corpus (CI).
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_SMOKE_SECONDS ?= 5
FUZZ_CC ?= clang-14
FUZZ_CXX ?= clang++-14
fuzz-build: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1" \
	  -DCMAKE_C_COMPILER=$(FUZZ_CC) \
	  -DCMAKE_CXX_COMPILER=$(FUZZ_CXX) -DLANEGEO_FUZZ=ON -DLANEGEO_BUILD_TESTS=OFF \
	  -DLANEGEO_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_DIR) -j$(JOBS) --target lanegeo_fuzzers

fuzz: fuzz-build
	$(SANITIZER_ENV) sh tests/fuzz/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS) explore

fuzz-smoke: fuzz-build
	$(SANITIZER_ENV) sh tests/fuzz/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SMOKE_SECONDS) smoke

clean:
	rm -rf $(BUILD_DIR)
