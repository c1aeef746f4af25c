# Quick start (fresh Debian machine, as root):
#   make run    install what is missing, build Release, run the default study -> results/
#   make test   install what is missing, build Release, run every test (ctest)
BUILD_DIR ?= build
JOBS      ?= $(shell nproc)
SMCTUNE   := $(BUILD_DIR)/smctune
DEFAULT_STUDY ?= studies/paper-pendulum.toml
# `make run`: tune the PDPRL gains -> results/tune-pendulum/
TUNE_STUDY ?= studies/tune-pendulum.toml

.PHONY: setup configure build run test bench clean sanitize fuzz fuzz-build fuzz-smoke results
CCACHE_FLAG := $(shell command -v ccache >/dev/null 2>&1 && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Ninja (Debian ninja-build) for a build directory configured here for the first time: it
# starts a module's compilations before the modules below it are archived, so both cores
# stay busy through the long batch kernels (make's per-target order leaves one idle). A
# directory configured earlier keeps its generator (cmake refuses to switch).
generator = $(if $(wildcard $(1)/CMakeCache.txt),,$(shell command -v ninja >/dev/null 2>&1 && echo -G Ninja))

setup:
	@bash .ci/install-deps

configure: setup
	@cmake -S . -B $(BUILD_DIR) $(call generator,$(BUILD_DIR)) -DCMAKE_BUILD_TYPE=Release $(CCACHE_FLAG) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(SMCTUNE) tune $(TUNE_STUDY)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(SMCTUNE) bench

# `make results`: every shipped study's results and reports in results/ (scripts/regenerate-results).
results: build
	SMCTUNE=$(SMCTUNE) scripts/regenerate-results

# `make sanitize`: the whole test suite built with AddressSanitizer (+ LeakSanitizer) and
# UndefinedBehaviorSanitizer (gcc, RelWithDebInfo, frame pointers kept), every report
# fatal, run by ctest. Build dir build-sanitize/. See docs/fuzzing.md. Built without MPI:
# OpenMPI's own start-up allocations are reported by LeakSanitizer as leaks, and the rank
# layer is exercised by the MPI tests of `make test`. One batch width (SSE2, every x86-64
# has it): the three kernels are one template, and each takes minutes under ASan; `make
# test` covers every width the CPU runs. -O1 -g1 (line tables, all a sanitizer's stack
# trace needs): the heaviest file compiles in 80 s instead of 185 s at -O2 -g, and -O1 is
# the level AddressSanitizer's documentation recommends.
SANITIZE_DIR   ?= build-sanitize
# EIGEN_MALLOC_ALREADY_ALIGNED=1: under AddressSanitizer Eigen otherwise switches to its
# own over-aligned malloc, while prebuilt libraries (pagmo's cmaes, Ceres) allocate Eigen
# vectors with plain malloc; freeing those in our code would then be a mismatch. ASan's
# malloc returns 16-byte aligned blocks, which is all Eigen's default alignment needs.
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -DEIGEN_MALLOC_ALREADY_ALIGNED=1
# The user-plant example (ctest user_plant_example) is not rebuilt under the sanitizers:
# it compiles the example plant's batch kernels at every width, minutes each under
# AddressSanitizer; the registry path it takes is sanitized by tests/sim/plant_registry_test.cpp.
# The Python module (docs/python.md) is not built either: a sanitized shared module does
# not load into the uninstrumented python3; the library it calls is sanitized by the suite.
export ASAN_OPTIONS  ?= detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS ?= halt_on_error=1:print_stacktrace=1

sanitize: setup
	@cmake -S . -B $(SANITIZE_DIR) $(call generator,$(SANITIZE_DIR)) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DSMCTUNE_GLUE_AT_O0=ON -DSMCTUNE_HEADER_CHECK=OFF -DSMCTUNE_USER_PLANT_EXAMPLE=OFF -DSMCTUNE_PYTHON=OFF -DSMCTUNE_WITH_MPI=OFF -DSMCTUNE_BATCH_WIDTHS=2 $(CCACHE_FLAG) \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" >/dev/null
	@cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ctest --output-on-failure -j $(JOBS)

# `make fuzz`: the libFuzzer targets of fuzz/ (clang, separate build dir build-fuzz/),
# each run FUZZ_SECONDS; `make fuzz-smoke`: FUZZ_SMOKE_SECONDS each (what CI runs). The library
# is built with one batch width (SSE2): no fuzz target simulates, and each kernel takes
# minutes under ASan.
FUZZ_DIR           ?= build-fuzz
FUZZ_SECONDS       ?= 60
FUZZ_SMOKE_SECONDS ?= 15
FUZZ_CXX           ?= $(shell command -v clang++-14 || command -v clang++)
FUZZ_CC            ?= $(shell command -v clang-14 || command -v clang)

fuzz-build: setup
	@CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) cmake -S fuzz -B $(FUZZ_DIR) $(call generator,$(FUZZ_DIR)) -DSMCTUNE_BATCH_WIDTHS=2 $(CCACHE_FLAG) >/dev/null
	@cmake --build $(FUZZ_DIR) -j $(JOBS)

fuzz: fuzz-build
	fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

fuzz-smoke: fuzz-build
	fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SMOKE_SECONDS)

clean:
	rm -rf $(BUILD_DIR)
