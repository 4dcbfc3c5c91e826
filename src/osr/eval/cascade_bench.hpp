#pragma once
// `osr bench detect --cascade-model M`: the litter cascade (proposals + verifier) on 640×480
// street frames, beside the verifier alone over a sliding-window grid of the whole frame at
// every size (what a user of the classifier would run without proposals).

#include <opencv2/core.hpp>
#include <vector>

#include "osr/eval/bench_report.hpp"
#include "osr/vision/litter_cascade.hpp"

namespace osr::eval {

// The boxes the full-frame verifier scores: squares and 2:1 / 1:2 boxes whose short side is
// 24 · √2^j px (j = 0 … 5), at a stride of half the short side, wholly inside the frame.
std::vector<cv::Rect> sliding_windows(cv::Size frame);

// Times `cascade_640x480` and `verifier_full_frame` on the frames (CV_8UC3), cycling through
// them, with the ratio verifier_full_frame/cascade_640x480.
BenchReport bench_cascade(const vision::LitterCascadeModel& model,
                          const std::vector<cv::Mat>& frames, int runs);

}  // namespace osr::eval
