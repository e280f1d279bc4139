# gts — the two Quick-start commands of README.md:
#   make        install Debian packages, build, run the main job on the embedded default
#               problems (writes results/)
#   make test   install, build, run the test suite (ctest)
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
GTS   := $(BUILD)/gts

.PHONY: all deps configure build results test bench clean

all: results

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job: every command on its embedded default problem.
results: build
	bash scripts/main-job.sh $(GTS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	/usr/bin/python3 benches/sim_vs_scipy.py --build $(BUILD)

clean:
	rm -rf $(BUILD)
