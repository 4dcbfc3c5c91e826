// osr bench track: CAMSHIFT alone and the detect → track loop beside OpenCV's bare CamShift
// calls, CSRT and KCF, on the same 640×480 simulated frames (issue 12).

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "osr/eval/track_bench.hpp"

namespace osr::tools {

void add_bench_track_command(CLI::App& bench) {
  auto o = std::make_shared<eval::TrackBenchOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = bench.add_subcommand(
      "track", "CAMSHIFT and the track loop vs OpenCV's CamShift, CSRT and KCF at 640×480");
  cmd->add_option("--frames", o->frames, "simulated frames (run forth and back)")
      ->check(CLI::Range(2, 200))
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "timed passes per case")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  cmd->add_option("--detect-every", o->loop.detect_every,
                  "the loop's detector runs every this many frames while tracking")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", *json, "print JSON");
  cmd->callback([o, json] {
    const eval::BenchReport report = eval::bench_track(*o);
    if (*json)
      std::printf("%s\n", report.to_json().dump(2).c_str());
    else
      std::printf("%s", report.to_text().c_str());
  });
}

}  // namespace osr::tools
