// osr bench stereo: Birchfield–Tomasi beside OpenCV StereoBM, StereoSGBM and SGBM 3-way on one
// simulated 640×480 pair, 64 disparities, with each one's bad-pixel rate (issue 13).

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "osr/eval/stereo_bench.hpp"

namespace osr::tools {

void add_bench_stereo_command(CLI::App& bench) {
  auto o = std::make_shared<eval::StereoBenchOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = bench.add_subcommand(
      "stereo", "Birchfield-Tomasi vs OpenCV BM, SGBM and SGBM 3-way, 640x480, 64 disparities");
  cmd->add_option("--seed", o->seed, "simulated street pair")->capture_default_str();
  cmd->add_option("--threads", o->threads, "our matcher's threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "timed runs per case")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", *json, "print JSON");
  cmd->callback([o, json] {
    const eval::BenchReport report = eval::bench_stereo(*o);
    std::printf("%s", *json ? (report.to_json().dump(2) + "\n").c_str() : report.to_text().c_str());
  });
}

}  // namespace osr::tools
