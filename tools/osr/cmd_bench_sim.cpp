// osr bench sim: the simulated head's speed — a 640×480 stereo pair and one 682×100 tilt scan.

#include <cstdio>
#include <ctime>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "osr/eval/bench_report.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::tools {
namespace {

struct BenchSimOptions {
  std::uint64_t seed = 1;
  int threads = 2;
  int runs = 7;
  bool json = false;
};

void run(const BenchSimOptions& o) {
  if (o.threads < 1 || o.threads > 64) throw io::InputError("--threads", "", "must be in 1..64");
  if (o.runs < 1) throw io::InputError("--runs", "", "must be >= 1");
  const geometry::HeadGeometry geo = io::default_head_geometry();
  sim::Scene scene = sim::make_street_scene(o.seed);
  eval::BenchOptions bo;
  bo.runs = o.runs;
  eval::BenchReport report("sim", bo);
  const geometry::MotorAngles angles = geometry::kStandardHeadAngles;
  const geometry::Transform robot = geometry::Transform::Identity();
  for (int threads : {o.threads, 1}) {
    sim::CameraOptions co;
    co.threads = threads;
    const sim::StereoRenderer renderer(geo, co);
    std::uint64_t frame = 0;
    const std::string name = "render_stereo_640x480_threads" + std::to_string(threads);
    report.time_case(name, [&] { (void)renderer.render(scene, robot, angles, frame++); });
    if (o.threads == 1) break;
  }
  sim::SimulatedHeadOptions ho;
  ho.seed = o.seed;
  sim::SimulatedHead head(scene, geo, {}, ho);
  const head::TiltSweep sweep;  // 100 lines, 0…40°
  report.time_case("tilt_scan_682x100", [&] {
    (void)head.move_to({0.0, 0.0, 0.0});
    (void)sim::simulate_tilt_scan(head, sweep);
  });
  // CPU time of one single-threaded stereo render: on a shared machine the wall times above
  // include waiting for a core; this is what a frame costs.
  {
    sim::CameraOptions co;
    co.threads = 1;
    const sim::StereoRenderer renderer(geo, co);
    const std::clock_t c0 = std::clock();
    for (int i = 0; i < 3; ++i) (void)renderer.render(scene, robot, angles, 100 + i);
    report.add_figure("render_stereo_cpu_ms", 1000.0 * (std::clock() - c0) / CLOCKS_PER_SEC / 3);
    const std::clock_t c1 = std::clock();
    (void)head.move_to({0.0, 0.0, 0.0});
    (void)sim::simulate_tilt_scan(head, sweep);
    report.add_figure("tilt_scan_cpu_ms", 1000.0 * (std::clock() - c1) / CLOCKS_PER_SEC);
  }
  const std::string main_case = "render_stereo_640x480_threads" + std::to_string(o.threads);
  double median = 0;
  for (const auto& c : report.cases())
    if (c.name == main_case) median = c.median_ms();
  report.add_figure("stereo_frames_per_s", median > 0 ? 1000.0 / median : 0.0);
  if (o.threads != 1) report.add_ratio(main_case, "render_stereo_640x480_threads1");
  std::printf("%s\n", o.json ? report.to_json().dump(2).c_str() : report.to_text().c_str());
}

}  // namespace

void add_bench_sim_command(CLI::App& bench) {
  auto o = std::make_shared<BenchSimOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "sim", "Simulated head: 640x480 stereo render (N and 1 threads) and a 682x100 tilt scan");
  cmd->add_option("--seed", o->seed, "scene seed")->capture_default_str();
  cmd->add_option("--threads", o->threads, "render threads")->capture_default_str();
  cmd->add_option("--runs", o->runs, "timed runs per case")->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
