// osr eval track: the detect → track loop beside OpenCV's CSRT and KCF, on simulated driving
// sequences or on a real sequence in OTB's layout (issue 12).

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "osr/eval/track_eval.hpp"

namespace osr::tools {
namespace {

struct EvalTrackOptions {
  std::string otb;
  eval::TrackEvalOptions eval;
  bool no_detector = false;
  bool json = false;
};

void print(const eval::TrackEvalReport& r) {
  std::printf("osr eval track: %s\n", r.data.c_str());
  if (r.sequences > 1 || r.first_seed)
    std::printf("  %d sequences of %d frames from seed %llu\n", r.sequences, r.frames,
                static_cast<unsigned long long>(r.first_seed));
  std::printf("  %-12s %8s %10s %7s %10s %6s %9s %9s\n", "tracker", "success", "centre_px",
              "losses", "reacquire", "never", "id_switch", "ms/frame");
  for (const eval::TrackFigures& f : r.trackers) {
    char reacquire[32] = "-";
    if (f.reacquire_frames) std::snprintf(reacquire, sizeof reacquire, "%.1f", *f.reacquire_frames);
    std::printf("  %-12s %8.3f %10.1f %7d %10s %6d %9d %9.2f\n", f.tracker.c_str(), f.success_rate,
                f.center_error_px, f.losses, reacquire, f.never_reacquired, f.identity_switches,
                f.ms_per_frame);
  }
  std::printf("\n");
  for (const eval::TrackFigures& f : r.trackers)
    std::printf("  %s: %s\n", f.tracker.c_str(), f.protocol.c_str());
  std::printf("  success: IoU ≥ 0.5 over %d frames with the target visible\n",
              r.trackers.front().visible_frames);
  if (r.by_kind.empty()) return;
  std::printf("\n  the loop by target kind (hue: share of the first box's pixels carrying hue)\n");
  std::printf("  %-20s %9s %6s %8s\n", "kind", "sequences", "hue", "success");
  for (const eval::KindFigures& k : r.by_kind)
    std::printf("  %-20s %9d %6.2f %8.3f\n", k.kind.c_str(), k.sequences, k.hue_fraction,
                k.success_rate);
}

void run(EvalTrackOptions o) {
  o.eval.detector = !o.no_detector;
  const eval::TrackEvalReport r = o.otb.empty() ? eval::evaluate_tracking_on_simulation(o.eval)
                                                : eval::evaluate_tracking_on_otb(o.otb, o.eval);
  if (o.json)
    std::printf("%s\n", eval::to_json(r).dump(2).c_str());
  else
    print(r);
}

}  // namespace

void add_eval_track_command(CLI::App& eval) {
  auto o = std::make_shared<EvalTrackOptions>();
  CLI::App* cmd = eval.add_subcommand(
      "track", "Tracking: the detect → CAMSHIFT loop beside OpenCV's CSRT and KCF, against truth");
  cmd->add_option("--sequences", o->eval.sequences, "simulated sequences")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--first-seed", o->eval.first_seed,
                  "first sequence seed (tune below 1000, report from 1000)")
      ->capture_default_str();
  cmd->add_option("--frames", o->eval.frames, "frames per simulated sequence")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  cmd->add_option("--detect-every", o->eval.loop.detect_every,
                  "the loop's detector runs every this many frames while tracking")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--no-detector", o->no_detector,
                "the loop without re-detection (colour only) on simulated sequences");
  cmd->add_flag(
      "--no-peers", [o](std::int64_t) { o->eval.peers = false; },
      "only the loop, not CSRT and KCF");
  cmd->add_option("--otb", o->otb, "a real sequence in OTB's layout (img/, groundtruth_rect.txt)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
