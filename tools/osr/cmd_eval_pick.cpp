// osr eval pick: the pipeline cleaning held-out simulated streets, scored against the truth.

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "osr/eval/pick_eval.hpp"
#include "pick_model.hpp"

namespace osr::tools {
namespace {

struct EvalPickOptions {
  int scenes = 10;
  std::uint64_t first_seed = 1000;
  double max_seconds = 900.0;
  std::string model;
  bool json = false;
  std::string lrf_search =
      pipeline::to_string(eval::PickOptions::default_pick_pipeline().lrf_search);
};

void print_pick(const eval::PickEvalReport& r) {
  const eval::PickSummary& s = r.summary;
  std::printf("osr eval pick: %d simulated streets from seed %llu, detector %s\n", s.scenes,
              static_cast<unsigned long long>(r.first_seed), r.model.c_str());
  std::printf("  present %d, collected %d (collected_ratio %.3f)\n", s.present, s.collected,
              s.collected_ratio);
  std::printf("  grasp_success_rate %.3f (%d held of %d grasps), mis_sorted %d\n",
              s.grasp_success_rate, s.grasps_held, s.grasp_attempts, s.mis_sorted);
  std::printf(
      "  safety_stops %d, protective_stops %d, pedestrian_contacts %d (%d while the robot moved)\n",
      s.safety_stops, s.protective_stops, s.pedestrian_contacts, s.contacts_while_moving);
  std::printf("  mean_seconds_per_item %.1f s simulated (%.0f s simulated, %.0f s wall in all)\n",
              s.mean_seconds_per_item, s.sim_seconds, s.wall_seconds);
  std::printf(
      "  posture errors over %d measured items: position mean %.0f mm max %.0f mm, yaw mean %.1f° "
      "max %.1f°\n",
      s.measured, 1000 * s.mean_position_error_m, 1000 * s.max_position_error_m,
      s.mean_yaw_error_deg, s.max_yaw_error_deg);
  std::printf("  failures:");
  for (const char* cause :
       {"not_detected", "lost", "mis_measured", "grasp_missed", "out_of_reach", "timeout"})
    std::printf(" %s %d", cause, s.failures.count(cause) ? s.failures.at(cause) : 0);
  std::printf("\n");
}

void run(const EvalPickOptions& o) {
  const PickModel model = pick_model(o.model);
  eval::PickEvalOptions eo;
  eo.scenes = o.scenes;
  eo.first_seed = o.first_seed;
  eo.pick.max_seconds = o.max_seconds;
  eo.pick.pipeline.lrf_search = pipeline::lrf_search_from_string(o.lrf_search).value();
  const eval::PickEvalReport r =
      eval::evaluate_pick(model.model, model.name, eo, [&](int i, const eval::PickSummary& s) {
        std::fprintf(stderr, "scene %llu: collected %d of %d, %.0f s simulated, %.0f s wall\n",
                     static_cast<unsigned long long>(o.first_seed + i), s.collected, s.present,
                     s.sim_seconds, s.wall_seconds);
      });
  if (o.json)
    std::printf("%s\n", eval::to_json(r).dump(2).c_str());
  else
    print_pick(r);
}

}  // namespace

void add_eval_pick_command(CLI::App& eval) {
  auto o = std::make_shared<EvalPickOptions>();
  CLI::App* cmd =
      eval.add_subcommand("pick", "The pipeline cleaning simulated streets, against truth");
  cmd->add_option("--scenes", o->scenes, "street scenes")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--first-seed", o->first_seed, "seed of the first scene (>= 1000: held out)")
      ->capture_default_str();
  cmd->add_option("--max-seconds", o->max_seconds, "simulated time limit per scene, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  add_pick_options(cmd, o->model, o->lrf_search);
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
