// osr eval scan: the LRF measuring path (PSF or RHT, segmentation, bottle posture) scored on
// the simulator's street scenes with their truth (default), or on the geometric synthetic
// scans of cloud/synthetic_scene.hpp (--source synthetic). See app/scan_eval.hpp.

#include <cstdint>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "commands.hpp"
#include "osr/eval/scan_eval.hpp"
#include "osr/io/head_config.hpp"

namespace osr::tools {
namespace {

struct EvalScanOptions {
  int scenes = 20;
  std::string method = "psf";
  std::string source = "sim";
  std::uint64_t seed = 1;
  int min_points = 30;
  bool objects = false;
  bool json = false;
};

// A figure for people: ratios and errors to 3–4 digits, "-" for none.
std::string text(const std::optional<double>& v) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", *v);
  return buf;
}

void print_group(const std::string& name, const eval::GroupFigures& g) {
  std::printf("  %-10s %4zu %4zu %6s %6s %8s %8s %8s %8s %8s\n", name.c_str(), g.objects,
              g.detected, text(g.detection_rate).c_str(), text(g.pose_accuracy).c_str(),
              text(g.center_error_mm_median).c_str(), text(g.center_error_mm_p90).c_str(),
              text(g.axis_error_deg_median).c_str(), text(g.axis_error_deg_p90).c_str(),
              text(g.yaw_error_deg_median).c_str());
}

void run(const EvalScanOptions& o) {
  eval::ScanEvalOptions e;
  e.source = o.source == "synthetic" ? eval::ScanSource::kSynthetic : eval::ScanSource::kSimulator;
  e.scenes = o.scenes;
  e.first_seed = o.seed;
  e.method = o.method == "rht" ? cloud::PlaneMethod::kRht : cloud::PlaneMethod::kPsf;
  e.score.min_points = o.min_points;
  e.list_objects = o.objects;
  const eval::ScanEvalReport r = eval::evaluate_scans(e, io::default_head_geometry());
  if (o.json) {
    std::printf("%s\n", eval::to_json(r).dump(2).c_str());
    return;
  }
  std::printf("osr eval scan: %d %s scenes from seed %llu, method %s\n", o.scenes, o.source.c_str(),
              static_cast<unsigned long long>(o.seed), o.method.c_str());
  std::printf("  scored: %s\n", r.should_detect.c_str());
  std::printf("  %-26s %d\n", "floor_found", r.floor_found);
  std::printf("  %-26s %s\n", "floor_precision", text(r.floor_precision).c_str());
  std::printf("  %-26s %s\n", "floor_recall", text(r.floor_recall).c_str());
  std::printf("  %-26s %s\n", "plane_angle_error_deg", text(r.plane_angle_error_deg).c_str());
  std::printf("  %-26s %zu\n", "unmatched_objects", r.unmatched_objects);
  if (r.not_scored_out_of_range)
    std::printf("  %-26s %zu\n", "not_scored_out_of_range", *r.not_scored_out_of_range);
  if (r.not_scored_too_few_points)
    std::printf("  %-26s %zu\n", "not_scored_too_few_points", *r.not_scored_too_few_points);
  std::printf("  %-26s %s\n", "ms_median", text(r.ms_median).c_str());
  std::printf("  %-10s %4s %4s %6s %6s %8s %8s %8s %8s %8s\n", "objects", "n", "det", "rate",
              "pose", "ctr_mm", "ctr_p90", "axis_deg", "axis_p90", "yaw_deg");
  print_group("all", r.all);
  for (const auto& [cls, g] : r.by_class) print_group(cls, g);
  for (const auto& [band, g] : r.by_distance) print_group(band, g);
  if (r.per_object) {
    const nlohmann::json j = eval::to_json(r);
    for (const auto& ob : j["per_object"]) std::printf("  %s\n", ob.dump().c_str());
  }
  std::printf("  goals: median centre error <= %g mm, median axis error <= %g deg\n",
              r.goal_center_error_mm, r.goal_axis_error_deg);
}

}  // namespace

void add_eval_scan_command(CLI::App& eval) {
  auto o = std::make_shared<EvalScanOptions>();
  CLI::App* cmd = eval.add_subcommand(
      "scan", "Floor removal and bottle posture on simulated (or synthetic) tilt scans with truth");
  cmd->add_option("--scenes", o->scenes, "number of scenes (sim: seeds S … S+N−1)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--method", o->method, "plane finder")
      ->check(CLI::IsMember({"psf", "rht"}))
      ->capture_default_str();
  cmd->add_option("--source", o->source,
                  "sim: the simulator's street scenes; synthetic: synthetic::random_scene")
      ->check(CLI::IsMember({"sim", "synthetic"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "first scene seed (synthetic: the generators' seed)")
      ->capture_default_str();
  cmd->add_option("--min-points", o->min_points,
                  "sim: scan points an object needs to count as should-be-detected")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_flag("--objects", o->objects, "list every scored object's figures");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
