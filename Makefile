# gts — the two Quick-start commands of README.md:
#   make        install Debian packages, build, run the main job on the embedded default
#               problems (writes results/)
#   make test   install, build, run the test suite (ctest)
#   make studies    the studies behind results/ that the main job does not run (studies/README.md)
#   make format-check   clang-format over every C++ file (CI); make format applies it
#   make sanitize   everything under ASan + UBSan in build-sanitize, then ctest (issue 11)
#   make fuzz       libFuzzer harnesses of the parsers (Clang) in build-fuzz, FUZZ_SECONDS each
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
GTS   := $(BUILD)/gts

.PHONY: all deps configure build results studies test bench clean fuzz sanitize format format-check

all: results

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job: each command once on its embedded default problem (about 30 s).
results: build
	bash scripts/main-job.sh $(GTS)

# Every study behind results/ the main job does not run (~50 min; STIFF_MONTE_CARLO=1: +3 h).
studies: build
	bash studies/run_all.sh $(GTS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

bench: build
	/usr/bin/python3 benches/sim_vs_scipy.py $(BUILD)
	/usr/bin/python3 benches/long_horizon.py $(BUILD)

# --- sanitizers and fuzzing (tests/fuzz/README.md) ------------------------------------------
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD     ?= build-fuzz
FUZZ_SECONDS   ?= 60
FUZZ_HARNESSES ?= problem tune_problem identify_problem log
# Extra libFuzzer flags; extra CMake flags (e.g. -DGTS_FUZZ_TOLERATE_YAML_EXCEPTIONS=ON).
FUZZ_FLAGS     ?= -timeout=10 -report_slow_units=1
FUZZ_CMAKE     ?=

# The whole build and test suite under ASan + UBSan (any report fails its test), built with
# Clang: GCC 12 with -fsanitize=undefined takes > 25 min to compile one Jet-heavy file
# (tune/smooth_nlp.cpp), Clang 14 under 2 min. -O1 -g1: line tables for the reports. Leaks of
# third-party libraries only: tests/sanitize/lsan.supp.
sanitize: deps
	bash scripts/install-deps.sh --sanitize
	CC=clang CXX=clang++ cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DGTS_SANITIZE=ON "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DBUILD_BENCHMARKS=OFF
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp; \
	ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j2

# Each harness fuzzed for FUZZ_SECONDS on a scratch copy of its seed corpus (new inputs go to
# $(FUZZ_BUILD)/corpus/<name>, never into tests/fuzz/corpus); crashes, slow inputs (> 1 s)
# and timeouts land in $(FUZZ_BUILD)/artifacts/<name>/. Fails when any harness failed.
fuzz: deps
	bash scripts/install-deps.sh --sanitize
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DGTS_FUZZ=ON -DBUILD_BENCHMARKS=OFF $(FUZZ_CMAKE)
	cmake --build $(FUZZ_BUILD) --target fuzz_harnesses -j $(JOBS)
	@failed=""; for h in $(FUZZ_HARNESSES); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$h $(FUZZ_BUILD)/artifacts/$$h; \
	  echo "== fuzz_$$h for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD)/tests/fuzz/fuzz_$$h -max_total_time=$(FUZZ_SECONDS) $(FUZZ_FLAGS) \
	    -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$h/ $(FUZZ_BUILD)/corpus/$$h \
	    tests/fuzz/corpus/$$h < /dev/null || failed="$$failed $$h"; \
	done; \
	if [ -n "$$failed" ]; then echo "fuzz: failed:$$failed (see $(FUZZ_BUILD)/artifacts)"; exit 1; fi

# clang-format (the repository's .clang-format: Google, 100 columns) over every C++ file git
# tracks; format-check fails on the first file that would change (CI runs it).
FORMAT_FILES = $(shell git ls-files '*.cpp' '*.hpp')
format:
	clang-format -i $(FORMAT_FILES)
format-check:
	@clang-format --dry-run -Werror $(FORMAT_FILES) && echo "format-check: $(words $(FORMAT_FILES)) files clean"

clean:
	rm -rf $(BUILD)
