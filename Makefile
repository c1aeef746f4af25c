# Quick start (fresh Debian machine, as root):
#   make run    install what is missing, build Release, run the default study -> results/
#   make test   install what is missing, build Release, run every test (ctest)
BUILD_DIR ?= build
JOBS      ?= $(shell nproc)
SMCTUNE   := $(BUILD_DIR)/smctune
DEFAULT_STUDY ?= studies/paper-pendulum.toml
# `make run`: tune the PDPRL gains (issue 4) -> results/tune-pendulum/
TUNE_STUDY ?= studies/tune-pendulum.toml

.PHONY: setup configure build run test bench clean

setup:
	@bash .ci/install-deps

configure: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release \
	  $(shell command -v ccache >/dev/null 2>&1 && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(SMCTUNE) tune $(TUNE_STUDY)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(SMCTUNE) bench

clean:
	rm -rf $(BUILD_DIR)
