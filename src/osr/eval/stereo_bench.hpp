#pragma once
// osr bench stereo: the Birchfield–Tomasi matcher beside OpenCV's StereoBM, StereoSGBM and
// StereoSGBM 3-way on one simulated 640×480 street pair, 64 disparities (0–63), each case's
// bad-pixel rate (bad1 over the non-occluded pixels with truth ≤ 63, holes bad) beside its time.

#include <cstdint>
#include <string>

#include "osr/eval/bench_report.hpp"

namespace osr::eval {

struct StereoBenchOptions {
  std::uint64_t seed = 1000;  // the simulated street pair
  int threads = 2;            // our matcher's threads (OpenCV uses its own pool)
  int runs = 7;
  std::string validate() const;
};

BenchReport bench_stereo(const StereoBenchOptions& options);

}  // namespace osr::eval
