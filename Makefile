# Thin wrapper over the CMake presets. `make demo` and `make test` are the quick start.
.PHONY: all deps configure build demo test test-release test-asan bench format clean

JOBS ?= $(shell nproc)
# `osr bench <what>` cases run by `make bench`; each method adds its name.
BENCHES :=
BENCHES += lrf
BENCHES += sim
BENCHES += detect
BENCHES += stereo

all: build

deps:
	@scripts/install-deps

build/release/build.ninja: CMakeLists.txt CMakePresets.json | deps
	@cmake --preset release >/dev/null

build/asan/build.ninja: CMakeLists.txt CMakePresets.json | deps
	@cmake --preset asan >/dev/null

configure: build/release/build.ninja

build: deps build/release/build.ninja
	@cmake --build --preset release -j $(JOBS)

demo: build
	build/release/tools/osr/osr demo --force

test-release: build
	ctest --preset release -j $(JOBS)

test-asan: deps build/asan/build.ninja
	@cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

test: test-release test-asan

bench: build
	@for what in $(BENCHES); do build/release/tools/osr/osr bench $$what || exit 1; done

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build

# osr bench scan: PCL's RANSAC is its baseline, a benchmark-only dependency.
BENCHES += scan
.PHONY: bench-pcl
bench: bench-pcl
bench-pcl: build
	@scripts/install-pcl
	@cmake --preset release -DOSR_BUILD_PCL_BENCH=ON >/dev/null
	@cmake --build --preset release -j $(JOBS)

# osr bench track: CAMSHIFT and the detect → track loop beside OpenCV's CamShift, CSRT and KCF.
BENCHES += track

# osr bench ros: the ROS 1 bridge at the head's rates on loopback (built when ROS 1 is found).
ifneq ($(wildcard /usr/include/ros/ros.h),)
BENCHES += ros
endif
# osr bench pipeline: wall against simulated time of every stage of the Fig. 3 pipeline.
BENCHES += pipeline
