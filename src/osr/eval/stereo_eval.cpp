#include "osr/eval/stereo_eval.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/error.hpp"
#include "osr/eval/scan_eval.hpp"
#include "osr/eval/scan_evaluation.hpp"
#include "osr/eval/sim_stereo_pair.hpp"
#include "osr/eval/stereo_baselines.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"
#include "osr/io/image_files.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/stereo/bt_matcher.hpp"
#include "osr/stereo/target_position.hpp"

namespace osr::eval {
namespace {

constexpr int kSimMaxDisparity = 127;  // the ground 0.5 m below the image's bottom edge

cv::Mat gray(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

PairResult score_pair(const std::string& name, const cv::Mat& left, const cv::Mat& right,
                      const cv::Mat& truth, cv::Mat mask, int max_disparity, int threads) {
  // Evaluated: truth within the searched range and non-occluded.
  mask = mask & (truth <= max_disparity) & (truth > 0);
  PairResult r;
  r.name = name;
  r.max_disparity = max_disparity;
  stereo::MatcherOptions o;
  o.max_disparity = max_disparity;
  o.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat ours = stereo::match_stereo(left, right, o);
  r.ours_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.ours = stereo::score_disparity(ours, truth, mask);
  o.subpixel = false;
  r.ours_whole_pixel = stereo::score_disparity(stereo::match_stereo(left, right, o), truth, mask);
  r.bm = stereo::score_disparity(opencv_disparity(left, right, max_disparity, OpenCvMatcher::kBm),
                                 truth, mask);
  r.sgbm = stereo::score_disparity(
      opencv_disparity(left, right, max_disparity, OpenCvMatcher::kSgbm), truth, mask);
  return r;
}

PairResult tsukuba(const std::string& dir, int threads) {
  const cv::Mat left = io::read_gray_image(dir + "/tsukuba_l.png");
  const cv::Mat right = io::read_gray_image(dir + "/tsukuba_r.png");
  const cv::Mat truth16 = io::read_gray_image(dir + "/groundtruth.png");
  const cv::Mat nonocc = io::read_gray_image(dir + "/nonocc.png");
  cv::Mat truth;
  truth16.convertTo(truth, CV_32F, 1.0 / 16.0);  // groundtruth.png = 16 × disparity
  return score_pair("tsukuba", left, right, truth, nonocc > 128, 15, threads);
}

sim::Scene target_scene(std::uint64_t seed) {
  sim::SceneOptions o;
  o.litter_near_m = 0.5;
  o.litter_far_m = 4.0;
  o.litter_half_angle = 0.35;
  o.pedestrians = 0;
  return sim::make_street_scene(seed, o);
}

// The LRF's measurement of every litter object of the scene: the head's tilt sweep (osr sim
// scene's) and osr eval scan's path, each true object scored against the measured ones.
SceneScore lrf_scores(const sim::Scene& scene, const geometry::HeadGeometry& head,
                      std::uint64_t seed) {
  sim::SimulatedHeadOptions ho;
  ho.seed = seed;
  sim::SimulatedHead sim_head(scene, head, {}, ho);
  const PointGrid grid = sim::simulate_tilt_scan(sim_head, head::TiltSweep{}).grid;
  cloud::ScanMeasurementOptions measure;
  measure.psf.viewpoint = measure.rht.viewpoint = head.kinematics.pivot_in_robot;
  measure.seed = seed;
  ScoreOptions score;
  score.max_distance = 4.0;
  return score_scan(scan_truth(sim_head.scene(), sim_head.world_from_robot()), grid,
                    cloud::measure_scan(grid, measure), score);
}

double upper_median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double lower_rank_quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// The errors of the targets from_m ≤ distance < to_m: medians and p90 of those measured.
DepthBin depth_bin(const std::vector<TargetResult>& targets, double from_m, double to_m) {
  DepthBin bin{from_m, to_m};
  std::vector<double> depth, centre, lrf_centre;
  for (const auto& t : targets) {
    if (t.distance_m < bin.from_m || t.distance_m >= bin.to_m) continue;
    ++bin.targets;
    if (t.lrf_measured) {
      ++bin.lrf_measured;
      lrf_centre.push_back(t.lrf_centre_error_mm);
    }
    if (!t.measured) continue;
    ++bin.measured;
    depth.push_back(t.depth_error_mm);
    centre.push_back(t.centre_error_mm);
  }
  bin.median_depth_error_mm = upper_median(depth);
  bin.median_centre_error_mm = upper_median(centre);
  bin.p90_centre_error_mm = lower_rank_quantile(centre, 0.9);
  bin.lrf_median_centre_error_mm = upper_median(lrf_centre);
  bin.lrf_p90_centre_error_mm = lower_rank_quantile(lrf_centre, 0.9);
  return bin;
}

}  // namespace

std::string StereoEvalOptions::validate() const {
  if (threads < 1) return "threads must be >= 1";
  return "";
}

StereoEvalResult evaluate_stereo(const StereoEvalOptions& options) {
  require_valid(options, "evaluate_stereo");
  StereoEvalResult result;
  if (!options.tsukuba_dir.empty())
    result.pairs.push_back(tsukuba(options.tsukuba_dir, options.threads));
  const geometry::HeadGeometry head = io::default_head_geometry();
  const geometry::MotorAngles angles = geometry::kStandardHeadAngles;
  for (std::uint64_t seed : options.pair_seeds) {
    const SimStereoPair p = simulate_stereo_pair(sim::make_street_scene(seed), head, angles, seed);
    result.pairs.push_back(score_pair("sim_street_" + std::to_string(seed), gray(p.left),
                                      gray(p.right), p.truth, p.nonoccluded, kSimMaxDisparity,
                                      options.threads));
  }
  std::vector<std::uint64_t> seeds = options.target_seeds;
  if (seeds.empty())
    for (std::uint64_t s = 1000; s < 1012; ++s) seeds.push_back(s);
  const geometry::Transform robot_from_left = head.robot_from_left_camera(angles);
  for (std::uint64_t seed : seeds) {
    const sim::Scene scene = target_scene(seed);
    const SimStereoPair p = simulate_stereo_pair(scene, head, angles, seed);
    const SceneScore lrf = lrf_scores(scene, head, seed);
    stereo::MatcherOptions o;
    o.max_disparity = kSimMaxDisparity;
    o.threads = options.threads;
    o.fill_holes = false;  // the target's points: checked pixels only, no guessed background
    const cv::Mat disparity = stereo::match_stereo(p.left, p.right, o);
    const auto geo =
        stereo::RectifiedGeometry::ideal(head.left_intrinsics, head.stereo_rig().baseline());
    for (const auto& ob : p.scene_truth.objects) {
      if (!ob.box_left || ob.visible_pixels_left < 100) continue;
      const auto& b = *ob.box_left;
      if (b[0] < 1 || b[1] < 1 || b[0] + b[2] > head.left_intrinsics.width - 1 ||
          b[1] + b[3] > head.left_intrinsics.height - 1)
        continue;  // cut by the image's edge
      TargetResult t;
      t.seed = seed;
      t.object = ob.index;
      t.kind = ob.kind_name;
      t.standing = ob.standing;
      t.distance_m = ob.centre_robot.head<2>().norm();
      const auto m = stereo::measure_target(disparity, geo, robot_from_left, b);
      if (m) {
        t.measured = true;
        const Eigen::Vector3d truth_cam = robot_from_left.inverse() * ob.centre_robot;
        t.depth_error_mm = 1e3 * std::abs(m->centre_left_camera.z() - truth_cam.z());
        t.centre_offset_mm = 1e3 * (m->centre_robot - ob.centre_robot);
        t.centre_error_mm = t.centre_offset_mm.norm();
        t.radius_mm = 1e3 * m->radius_m;
      }
      const BottleScore& by_lrf = lrf.bottles.at(static_cast<std::size_t>(ob.index));
      t.lrf_measured = by_lrf.detected;
      t.lrf_points = by_lrf.points;
      t.lrf_centre_error_mm = 1e3 * by_lrf.center_error;
      result.targets.push_back(t);
    }
  }
  const double edges[] = {0.5, 1.0, 1.5, 2.0, 3.0, 4.0};
  for (int i = 0; i + 1 < 6; ++i)
    result.depth_error.push_back(depth_bin(result.targets, edges[i], edges[i + 1]));
  result.within_2m = depth_bin(result.targets, 0.5, 2.0);
  return result;
}

namespace {
nlohmann::json bin_json(const DepthBin& b) {
  return {{"range_m", {b.from_m, b.to_m}},
          {"targets", b.targets},
          {"measured", b.measured},
          {"median_depth_error_mm", b.median_depth_error_mm},
          {"median_centre_error_mm", b.median_centre_error_mm},
          {"p90_centre_error_mm", b.p90_centre_error_mm},
          {"lrf",
           {{"measured", b.lrf_measured},
            {"median_centre_error_mm", b.lrf_median_centre_error_mm},
            {"p90_centre_error_mm", b.lrf_p90_centre_error_mm}}}};
}
nlohmann::json score_json(const stereo::DisparityScore& s) {
  return {{"bad1", s.bad1}, {"bad2", s.bad2}, {"coverage", s.coverage}};
}
}  // namespace

nlohmann::json to_json(const StereoEvalResult& r) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.pairs)
    pairs.push_back({{"name", p.name},
                     {"max_disparity", p.max_disparity},
                     {"evaluated_pixels", p.ours.evaluated},
                     {"bad1", p.ours.bad1},
                     {"bad2", p.ours.bad2},
                     {"coverage", p.ours.coverage},
                     {"ms", p.ours_ms},
                     {"whole_pixel", score_json(p.ours_whole_pixel)},
                     {"opencv_bm", score_json(p.bm)},
                     {"opencv_sgbm", score_json(p.sgbm)}});
  nlohmann::json bins = nlohmann::json::array();
  for (const auto& b : r.depth_error) bins.push_back(bin_json(b));
  nlohmann::json targets = nlohmann::json::array();
  for (const auto& t : r.targets)
    targets.push_back(
        {{"seed", t.seed},
         {"object", t.object},
         {"kind", t.kind},
         {"standing", t.standing},
         {"distance_m", t.distance_m},
         {"measured", t.measured},
         {"depth_error_mm", t.measured ? nlohmann::json(t.depth_error_mm) : nullptr},
         {"centre_error_mm", t.measured ? nlohmann::json(t.centre_error_mm) : nullptr},
         {"centre_offset_mm", t.measured
                                  ? nlohmann::json({t.centre_offset_mm.x(), t.centre_offset_mm.y(),
                                                    t.centre_offset_mm.z()})
                                  : nlohmann::json(nullptr)},
         {"radius_mm", t.measured ? nlohmann::json(t.radius_mm) : nullptr},
         {"lrf",
          {{"measured", t.lrf_measured},
           {"points", t.lrf_points},
           {"centre_error_mm",
            t.lrf_measured ? nlohmann::json(t.lrf_centre_error_mm) : nullptr}}}});
  return {{"pairs", pairs},
          {"depth_error", bins},
          {"within_2m", bin_json(r.within_2m)},
          {"targets", targets}};
}

std::string to_text(const StereoEvalResult& r) {
  std::string s;
  char line[256];
  s += "pair                 bad1    bad2   cover | whole-px bad1 | BM bad1  bad2 | SGBM bad1  "
       "bad2\n";
  for (const auto& p : r.pairs) {
    std::snprintf(
        line, sizeof line,
        "%-18s %6.2f%% %6.2f%% %6.1f%% | %6.2f%%       | %6.2f%% %6.2f%% | %6.2f%% %6.2f%%\n",
        p.name.c_str(), 100 * p.ours.bad1, 100 * p.ours.bad2, 100 * p.ours.coverage,
        100 * p.ours_whole_pixel.bad1, 100 * p.bm.bad1, 100 * p.bm.bad2, 100 * p.sgbm.bad1,
        100 * p.sgbm.bad2);
    s += line;
  }
  s += "target distance  targets | stereo: measured  median depth  median centre  p90 centre "
       "| LRF: measured  median centre  p90 centre\n";
  for (const auto& b : r.depth_error) {
    std::snprintf(line, sizeof line,
                  "%.1f-%.1f m        %4d    |         %4d    %7.1f mm    %7.1f mm  %7.1f mm "
                  "|      %4d      %7.1f mm  %7.1f mm\n",
                  b.from_m, b.to_m, b.targets, b.measured, b.median_depth_error_mm,
                  b.median_centre_error_mm, b.p90_centre_error_mm, b.lrf_measured,
                  b.lrf_median_centre_error_mm, b.lrf_p90_centre_error_mm);
    s += line;
  }
  const DepthBin& near = r.within_2m;
  std::snprintf(line, sizeof line,
                "within 2 m (%d targets): stereo median centre %.1f mm (%d measured), LRF %.1f mm "
                "(%d measured)\n",
                near.targets, near.median_centre_error_mm, near.measured,
                near.lrf_median_centre_error_mm, near.lrf_measured);
  s += line;
  return s;
}

}  // namespace osr::eval
