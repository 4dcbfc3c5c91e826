#pragma once
// `osr bench track`: CAMSHIFT alone, the whole loop (with the detector's periodic
// confirmation), the bare OpenCV calls the demo makes (cvtColor, inRange, calcBackProject,
// CamShift on the whole frame), and OpenCV contrib's CSRT and KCF, on the same 640×480
// frames of a simulated driving sequence, each run over the frames forth and back so the
// motion stays continuous.

#include <cstdint>
#include <string>

#include "osr/eval/bench_report.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::eval {

struct TrackBenchOptions {
  int frames = 20;                // simulated frames (a pass runs 2 × frames − 2 steps)
  std::uint64_t seed = 1;         // the sequence's seed
  int runs = 7;                   // timed passes per case
  vision::TrackLoopOptions loop;  // the loop's options (detect_every …)
  std::string validate() const;
};

// Throws InvalidOptions on invalid options.
BenchReport bench_track(const TrackBenchOptions& options);

}  // namespace osr::eval
