# The two commands of the README. Both install what is missing, configure and build.
#   make run    serve on $(HOST):$(PORT)
#   make test   every test (unit, API, in-process HTTP, end-to-end), then the same under
#               ASan and UBSan, then every fuzzer for CI_FUZZ_SECONDS each
#   make test-plain      the tests in the RelWithDebInfo build
#   make test-sanitize   the tests again, built with clang, ASan and UBSan (build-asan/)
#   make fuzz            every libFuzzer target for FUZZ_SECONDS each (build-asan/)
HOST ?= 127.0.0.1
PORT ?= 8080
BUILD_DIR ?= build
BUILD_TYPE ?= RelWithDebInfo
JOBS ?= $(shell nproc)
SANITIZE_DIR ?= build-asan
FUZZ_SECONDS ?= 60
# 0 lets libFuzzer pick a seed.
FUZZ_SEED ?= 0
# make test fuzzes each target for this long, from a fixed seed so that a run is repeatable.
CI_FUZZ_SECONDS ?= 20
CI_FUZZ_SEED ?= 1
# The sanitizer pass skips the end-to-end tests that start whole servers, clones or images,
# and the two kinds of measurement that instrumentation changes: memory handed back by
# glibc's allocator (ASan replaces it), measured peak memory and 100 ms latency bounds.
SANITIZE_EXCLUDE ?= standalone_clone|nginx_front|openapi_contract|openapi_lint|k8s_manifests|runtime_image|MemoryAtRest|MemoryEstimateTest.*MeasuredPeak|Within100ms
# ccache hashes paths relative to the source root, and not the working directory, so a
# second checkout below it (the standalone-clone test) reuses the objects of this one.
export CCACHE_BASEDIR ?= $(CURDIR)
export CCACHE_NOHASHDIR ?= 1

.PHONY: all deps configure build run test test-plain test-sanitize fuzz bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD_DIR)/build.ninja: deps CMakeLists.txt
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

configure: $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	./$(BUILD_DIR)/server/sketchlift serve --host $(HOST) --port $(PORT)

test:
	$(MAKE) test-plain
	$(MAKE) test-sanitize
	$(MAKE) fuzz FUZZ_SECONDS=$(CI_FUZZ_SECONDS) FUZZ_SEED=$(CI_FUZZ_SEED)

test-plain: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 600

$(SANITIZE_DIR)/build.ninja: deps CMakeLists.txt
	cmake -S . -B $(SANITIZE_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" -DCMAKE_CXX_COMPILER=clang++ \
	  -DSKETCHLIFT_SANITIZE=ON -DSKETCHLIFT_FUZZ=ON -DSKETCHLIFT_BUILD_BENCH=OFF

test-sanitize: $(SANITIZE_DIR)/build.ninja
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 1800 -E '$(SANITIZE_EXCLUDE)'

fuzz: $(SANITIZE_DIR)/build.ninja
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	FUZZ_SEED=$(FUZZ_SEED) ./tests/fuzz/run_fuzzers.sh $(SANITIZE_DIR) $(FUZZ_SECONDS)

bench: build
	./$(BUILD_DIR)/bench/run_benchmarks.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR)
