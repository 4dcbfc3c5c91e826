// osr eval scan: the LRF measuring path (PSF or RHT, segmentation, bottle posture) on random
// synthetic tilt scans with truth (cloud::random_scene rendered by the geometric URG model of
// cloud/synthetic_scene.hpp).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "osr/cloud/scan_evaluation.hpp"

namespace osr::tools {
namespace {

struct EvalScanOptions {
  int scenes = 20;
  std::string method = "psf";
  std::uint64_t seed = 1;
  bool json = false;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

void run(const EvalScanOptions& o) {
  std::mt19937_64 scene_rng(o.seed), noise_rng(o.seed ^ 0x9E3779B97F4A7C15ull);
  cloud::ScanMeasurementOptions measure;
  measure.method = o.method == "rht" ? cloud::PlaneMethod::kRht : cloud::PlaneMethod::kPsf;
  const cloud::SyntheticScanOptions scan;
  measure.psf.viewpoint = measure.rht.viewpoint = scan.kinematics.pivot_in_robot;
  std::size_t tp = 0, inliers = 0, truth = 0, bottles = 0, detected = 0, pose_ok = 0, extra = 0;
  int floors_found = 0;
  std::vector<double> angle, centre, axis, yaw, ms, centre_near, centre_far;
  for (int s = 0; s < o.scenes; ++s) {
    const cloud::SyntheticScene scene = cloud::random_scene({}, scene_rng);
    const cloud::PointGrid grid = cloud::render_synthetic_scan(scene, scan, noise_rng);
    measure.seed = o.seed + static_cast<std::uint64_t>(s);
    const auto t0 = std::chrono::steady_clock::now();
    const cloud::ScanMeasurement m = cloud::measure_scan(grid, measure);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    const cloud::SceneScore score = cloud::score_scan(scene, grid, m);
    tp += score.floor_true_positive;
    inliers += score.floor_inliers;
    truth += score.floor_truth;
    floors_found += score.floor_found;
    if (score.floor_found) angle.push_back(score.floor_angle_error_deg);
    extra += score.unmatched_objects;
    for (const auto& b : score.bottles) {
      ++bottles;
      if (!b.detected) continue;
      ++detected;
      pose_ok += b.pose_correct;
      centre.push_back(b.center_error * 1000);
      (b.distance < 1.25 ? centre_near : centre_far).push_back(b.center_error * 1000);
      axis.push_back(b.axis_error_deg);
      if (!b.truly_standing && b.pose_correct) yaw.push_back(b.yaw_error_deg);
    }
  }
  const double precision = inliers ? static_cast<double>(tp) / inliers : std::nan("");
  const double recall = truth ? static_cast<double>(tp) / truth : std::nan("");
  const nlohmann::json out = {
      {"what", "scan"},
      {"method", o.method},
      {"scenes", o.scenes},
      {"seed", o.seed},
      {"data", "synthetic URG-04LX tilt scans (cloud::random_scene, geometric URG model)"},
      {"floor_found", floors_found},
      {"floor_precision", number(precision)},
      {"floor_recall", number(recall)},
      {"plane_angle_error_deg", number(median(angle))},
      {"bottles", bottles},
      {"detection_rate", number(bottles ? static_cast<double>(detected) / bottles : std::nan(""))},
      {"pose_accuracy", number(detected ? static_cast<double>(pose_ok) / detected : std::nan(""))},
      {"center_error_mm_median", number(median(centre))},
      {"center_error_mm_p90", number(quantile(centre, 0.9))},
      {"center_error_mm_median_0.5_1.25m", number(median(centre_near))},
      {"center_error_mm_median_1.25_2m", number(median(centre_far))},
      {"axis_error_deg_median", number(median(axis))},
      {"yaw_error_deg_median", number(median(yaw))},
      {"yaw_error_deg_p90", number(quantile(yaw, 0.9))},
      {"unmatched_objects", extra},
      {"ms_median", number(median(ms))},
      {"goals", {{"center_error_mm_median", 10.0}, {"axis_error_deg_median", 3.0}}},
  };
  if (o.json) {
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("osr eval scan: %d synthetic scenes, method %s, seed %llu\n", o.scenes,
              o.method.c_str(), static_cast<unsigned long long>(o.seed));
  for (const auto& [key, value] : out.items()) {
    if (key == "what" || key == "method" || key == "scenes" || key == "seed" || key == "goals")
      continue;
    std::printf("  %-34s %s\n", key.c_str(), value.dump().c_str());
  }
  std::printf("  goals: median centre error <= 10 mm, median axis error <= 3 deg\n");
}

}  // namespace

void add_eval_scan_command(CLI::App& eval) {
  auto o = std::make_shared<EvalScanOptions>();
  CLI::App* cmd = eval.add_subcommand(
      "scan", "Floor removal and bottle posture on synthetic tilt scans with truth");
  cmd->add_option("--scenes", o->scenes, "number of random scenes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--method", o->method, "plane finder")
      ->check(CLI::IsMember({"psf", "rht"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the scenes, the noise and RHT")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
