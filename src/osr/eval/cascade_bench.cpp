#include "osr/eval/cascade_bench.hpp"

#include <cmath>

#include "osr/core/error.hpp"
#include "osr/eval/peak_memory.hpp"

namespace osr::eval {

std::vector<cv::Rect> sliding_windows(cv::Size frame) {
  std::vector<cv::Rect> out;
  for (int j = 0; j < 6; ++j) {
    const int side = static_cast<int>(std::lround(24 * std::pow(std::sqrt(2.0), j)));
    const int stride = std::max(1, side / 2);
    for (const cv::Size box :
         {cv::Size(side, side), cv::Size(2 * side, side), cv::Size(side, 2 * side)})
      for (int y = 0; y + box.height <= frame.height; y += stride)
        for (int x = 0; x + box.width <= frame.width; x += stride)
          out.emplace_back(x, y, box.width, box.height);
  }
  return out;
}

BenchReport bench_cascade(const vision::LitterCascadeModel& model,
                          const std::vector<cv::Mat>& frames, int runs) {
  OSR_CHECK(!frames.empty() && model.verifier.trained(),
            "bench_cascade: frames and a trained verifier");
  BenchOptions bo;
  bo.runs = runs;
  BenchReport report("detect_cascade", bo);
  size_t next = 0;
  auto frame = [&]() -> const cv::Mat& { return frames[next++ % frames.size()]; };
  size_t found = 0;
  report.time_case("cascade_640x480",
                   [&] { found += vision::detect_litter(frame(), model).size(); });
  const std::vector<cv::Rect> windows = sliding_windows(frames.front().size());
  double kept = 0;
  report.time_case("verifier_full_frame", [&] {
    // On all cores, as the cascade scores its boxes.
    for (const vision::ScoredBox& s : vision::score_boxes(frame(), windows, model.verifier))
      if (s.verdict.confidence >= model.options.min_confidence) kept += 1;
  });
  report.add_ratio("verifier_full_frame", "cascade_640x480");
  for (const auto& c : report.cases())
    report.add_figure(c.name + "_frames_per_s", 1000.0 / c.median_ms());
  report.add_figure("full_frame_windows", static_cast<double>(windows.size()));
  report.add_figure("peak_memory_mib", peak_memory_mib());
  (void)found;
  (void)kept;
  return report;
}

}  // namespace osr::eval
