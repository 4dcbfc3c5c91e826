// osr bench pipeline: wall and simulated time of every stage of the Fig. 3 pipeline on one
// simulated street, per pick cycle, and the camera frame rate while confirming and tracking.
// Goal: every stage's wall time below the simulated time it consumes (ratio < 1).

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "osr/eval/bench_report.hpp"
#include "osr/eval/pick_eval.hpp"
#include "pick_model.hpp"

namespace osr::tools {
namespace {

struct BenchPipelineOptions {
  std::uint64_t seed = 1;
  double max_seconds = 900.0;
  std::string model;
  bool json = false;
};

void run(const BenchPipelineOptions& o) {
  const PickModel model = pick_model(o.model);
  eval::BenchOptions bo;
  bo.warmup_runs = 0;
  bo.runs = 1;
  eval::BenchReport report("pipeline", bo);
  eval::PickOptions po;
  po.max_seconds = o.max_seconds;
  eval::PickSceneResult r;
  report.time_case("street_" + std::to_string(o.seed),
                   [&] { r = eval::run_pick_scene(o.seed, model.model, po); });
  double worst = 0, worst_compute = 0;
  for (const auto& [state, t] : r.run.timing) {
    const std::string name = pipeline::to_string(state);
    report.add_figure(name + "_wall_s", t.wall_s);
    report.add_figure(name + "_sim_s", t.sim_s);
    report.add_figure(name + "_sensor_wall_s", t.sensor_wall_s);
    if (t.sim_s > 0) {
      report.add_figure(name + "_wall_per_sim", t.wall_s / t.sim_s);
      // Without the simulated head's rendering and ray casting: the pipeline's own work.
      report.add_figure(name + "_compute_per_sim", (t.wall_s - t.sensor_wall_s) / t.sim_s);
      worst = std::max(worst, t.wall_s / t.sim_s);
      worst_compute = std::max(worst_compute, (t.wall_s - t.sensor_wall_s) / t.sim_s);
    }
  }
  const int cycles = std::max(1, r.summary.collected);
  report.add_figure("pick_cycles", r.summary.collected);
  report.add_figure("wall_s_per_pick_cycle", r.run.wall_s / cycles);
  report.add_figure("sim_s_per_pick_cycle", r.run.sim_s / cycles);
  report.add_figure("wall_per_sim_whole_run", r.run.sim_s > 0 ? r.run.wall_s / r.run.sim_s : 0);
  report.add_figure("worst_stage_wall_per_sim", worst);
  report.add_figure("worst_stage_compute_per_sim", worst_compute);
  report.add_figure("tracking_frames", r.run.tracking_frames);
  report.add_figure("tracking_frames_per_s_wall",
                    r.run.tracking_wall_s > 0 ? r.run.tracking_frames / r.run.tracking_wall_s : 0);
  report.add_figure("tracking_frames_per_s_sim",
                    r.run.tracking_sim_s > 0 ? r.run.tracking_frames / r.run.tracking_sim_s : 0);
  std::printf("%s\n", o.json ? report.to_json().dump(2).c_str() : report.to_text().c_str());
}

}  // namespace

void add_bench_pipeline_command(CLI::App& bench) {
  auto o = std::make_shared<BenchPipelineOptions>();
  CLI::App* cmd =
      bench.add_subcommand("pipeline", "Wall against simulated time of every pipeline stage");
  cmd->add_option("--seed", o->seed, "street seed")->capture_default_str();
  cmd->add_option("--max-seconds", o->max_seconds, "simulated time limit, s")
      ->capture_default_str();
  cmd->add_option("--model", o->model, "cascade model (default: the demo's cached one)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
