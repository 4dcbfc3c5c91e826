#pragma once
// osr eval stereo: the Birchfield–Tomasi matcher beside OpenCV's StereoBM and StereoSGBM on the
// real Middlebury pair (Tsukuba, ../shared/data/stereo/tsukuba) and on simulated street pairs
// (held-out seeds), bad1/bad2 over non-occluded pixels with holes counted as bad; and the
// target centre's error from its box against distance on simulated streets.

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "osr/stereo/disparity_metrics.hpp"

namespace osr::eval {

struct StereoEvalOptions {
  std::string tsukuba_dir;  // empty: no real pair
  std::vector<std::uint64_t> pair_seeds = {1000, 1001, 1002};
  std::vector<std::uint64_t> target_seeds;  // scenes for the target error (default 1000–1011)
  int threads = 2;
  std::string validate() const;
};

struct PairResult {
  std::string name;
  int max_disparity = 0;
  stereo::DisparityScore ours, ours_whole_pixel, bm, sgbm;
  double ours_ms = 0;
};

struct TargetResult {
  std::uint64_t seed = 0;
  int object = 0;
  std::string kind;
  bool standing = false;
  double distance_m = 0;  // horizontal distance of the true centre from Σr's origin
  bool measured = false;
  double depth_error_mm = 0;                                   // |Z| error of the centre in Σcl
  double centre_error_mm = 0;                                  // 3-D distance to the true centre
  Eigen::Vector3d centre_offset_mm = Eigen::Vector3d::Zero();  // Σr: measured − true
  double radius_mm = 0;                                        // the measured radius
  // The LRF on the same target: the tilt sweep of the same scene measured by PSF,
  // segmentation and the bottle posture (osr eval scan's path), matched within 100 mm.
  bool lrf_measured = false;
  std::size_t lrf_points = 0;      // the object's points in the tilt scan
  double lrf_centre_error_mm = 0;  // 3-D distance to the true centre
};

struct DepthBin {
  double from_m = 0, to_m = 0;
  int targets = 0, measured = 0;
  double median_depth_error_mm = 0, median_centre_error_mm = 0, p90_centre_error_mm = 0;
  int lrf_measured = 0;
  double lrf_median_centre_error_mm = 0, lrf_p90_centre_error_mm = 0;
};

struct StereoEvalResult {
  std::vector<PairResult> pairs;
  std::vector<TargetResult> targets;
  std::vector<DepthBin> depth_error;
  DepthBin within_2m;  // 0.5–2 m: the goal's range
};

StereoEvalResult evaluate_stereo(const StereoEvalOptions& options);

nlohmann::json to_json(const StereoEvalResult& result);
std::string to_text(const StereoEvalResult& result);

}  // namespace osr::eval
