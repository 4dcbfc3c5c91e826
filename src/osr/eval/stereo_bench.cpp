#include "osr/eval/stereo_bench.hpp"

#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/eval/sim_stereo_pair.hpp"
#include "osr/eval/stereo_baselines.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/head_config.hpp"
#include "osr/stereo/bt_matcher.hpp"
#include "osr/stereo/disparity_metrics.hpp"

namespace osr::eval {

std::string StereoBenchOptions::validate() const {
  if (threads < 1) return "threads must be >= 1";
  if (runs < 3) return "runs must be >= 3";
  return "";
}

BenchReport bench_stereo(const StereoBenchOptions& options) {
  require_valid(options, "bench_stereo");
  constexpr int kMaxDisparity = 63;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const SimStereoPair p = simulate_stereo_pair(sim::make_street_scene(options.seed), head,
                                               geometry::kStandardHeadAngles, options.seed);
  cv::Mat left, right;
  cv::cvtColor(p.left, left, cv::COLOR_BGR2GRAY);
  cv::cvtColor(p.right, right, cv::COLOR_BGR2GRAY);
  const cv::Mat mask = p.nonoccluded & (p.truth <= kMaxDisparity) & (p.truth > 0);
  BenchReport report("stereo", {.warmup_runs = 1, .runs = options.runs, .max_seconds = 10});
  stereo::MatcherOptions o;
  o.max_disparity = kMaxDisparity;
  o.threads = options.threads;
  cv::Mat out;
  auto timed = [&](const std::string& name, const auto& match) {
    report.time_case(name, [&] { out = match(); });
    report.add_figure(name + "_bad1", stereo::score_disparity(out, p.truth, mask).bad1);
  };
  timed("bt_dp_640x480", [&] { return stereo::match_stereo(left, right, o); });
  timed("opencv_bm_640x480",
        [&] { return opencv_disparity(left, right, kMaxDisparity, OpenCvMatcher::kBm); });
  timed("opencv_sgbm_640x480",
        [&] { return opencv_disparity(left, right, kMaxDisparity, OpenCvMatcher::kSgbm); });
  timed("opencv_sgbm_3way_640x480",
        [&] { return opencv_disparity(left, right, kMaxDisparity, OpenCvMatcher::kSgbm3Way); });
  report.add_ratio("bt_dp_640x480", "opencv_sgbm_3way_640x480");
  report.add_ratio("bt_dp_640x480", "opencv_sgbm_640x480");
  return report;
}

}  // namespace osr::eval
