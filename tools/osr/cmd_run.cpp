// osr run: the methods that have landed, on a sensor head — the real one (--head hw, devices
// from the config's `hardware:` section) or every device emulated (--head emulated: the URG
// and the stepper board on ptys, two cameras as folders of simulator frames).

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "hardware_heads.hpp"
#include "head_options.hpp"
#include "osr/core/units.hpp"
#include "osr/eval/head_run.hpp"
#include "osr/head/hardware_head.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/sim/scene.hpp"
#include "osr/urg_emulator/emulated_head.hpp"

namespace osr::tools {
namespace {

struct RunCliOptions {
  std::string head = "emulated";
  HeadOptions geometry;  // --config
  double max_seconds = 10.0;
  int max_frames = 0;
  int sweep_every = 10;
  int sweep_lines = 20;
  double sweep_from_deg = 0.0, sweep_to_deg = 40.0;
  std::string model;
  bool json = false;
  // --head emulated
  std::string scene = "street";
  std::uint64_t seed = 1;
  int frames = 60;
  std::string motor_faults = "none";
  int camera_freeze_at = 0;
};

head::HeadRunReport run_session(head::HardwareHead& head, const RunCliOptions& o) {
  eval::HeadRunRequest request;
  request.run.max_seconds = o.max_seconds;
  request.run.max_frames = o.max_frames;
  request.run.frames_per_sweep = o.sweep_every;
  request.run.sweep = {o.sweep_from_deg * kDeg, o.sweep_to_deg * kDeg, o.sweep_lines};
  if (!o.model.empty()) request.model = io::read_eigen_model(o.model);
  head::HeadRunReport report = eval::run_on_head(head, request);
  // The faults the devices rode out first, then the one that ended the run (if any).
  std::vector<head::FaultReport> faults = head.faults();
  faults.insert(faults.end(), report.faults.begin(), report.faults.end());
  report.faults = std::move(faults);
  return report;
}

void print(const RunCliOptions& o, const head::HeadRunReport& r) {
  if (o.json) {
    std::printf("%s\n", eval::to_json(r).dump().c_str());
    return;
  }
  std::printf("osr run --head %s: %d frames, %d tilt scans (%d scans), %zu detections\n",
              o.head.c_str(), r.frames, r.tilt_scans, r.scans, r.detections.size());
  for (const head::FaultReport& f : r.faults)
    std::printf("  fault (%s, %s): %s\n", head::to_string(f.source),
                f.recovered ? "recovered" : "stopped the run", f.detail.c_str());
  std::printf("stopped by: %s\n", r.stopped_by.c_str());
}

void run(const RunCliOptions& o) {
  head::HeadRunReport report;
  if (o.head == "hw") {
    report = run_session(*open_hardware_head(o.geometry), o);
  } else {
    urg_emulator::EmulatedHeadOptions e;
    e.scene = o.scene;
    e.seed = o.seed;
    e.frames = o.frames;
    e.camera_freeze_at = o.camera_freeze_at;
    std::string error;
    e.motor_faults = urg_emulator::parse_motor_faults(o.motor_faults, &error);
    if (!error.empty()) throw CLI::ValidationError("--motor-faults", error);
    const urg_emulator::EmulatedHardware hardware(o.geometry.load_head(), e);
    report = run_session(*hardware.make_head(), o);
  }
  print(o, report);
  for (const head::FaultReport& f : report.faults)
    if (!f.recovered) throw osr::Error("run stopped by a fault: " + f.detail);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run detection and tilt scans on the real head (--head hw) or on emulated devices");
  cmd->add_option("--head", o->head, "hw (the devices of --config's hardware: section) or emulated")
      ->check(CLI::IsMember({"hw", "emulated"}))
      ->capture_default_str();
  cmd->add_option("--config", o->geometry.config,
                  "sensor head YAML: geometry, calibration and (for hw) the hardware: section");
  cmd->add_option("--max-seconds", o->max_seconds, "stop after this many seconds")
      ->check(CLI::Range(0.001, 1e6))
      ->capture_default_str();
  cmd->add_option("--max-frames", o->max_frames,
                  "stop after this many stereo frames (0 = no limit)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--sweep-every", o->sweep_every, "a tilt sweep after every N frames (0 = none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_option("--sweep-lines", o->sweep_lines, "scans per tilt sweep")
      ->check(CLI::Range(2, 10000))
      ->capture_default_str();
  cmd->add_option("--sweep-from", o->sweep_from_deg, "tilt of the first line, degrees")
      ->capture_default_str();
  cmd->add_option("--sweep-to", o->sweep_to_deg, "tilt of the last line, degrees")
      ->capture_default_str();
  cmd->add_option("--model", o->model, "eigen model from osr train: detect on the left images");
  cmd->add_flag("--json", o->json,
                "print {\"frames\", \"scans\", \"tilt_scans\", \"faults\", \"detections\", "
                "\"stopped_by\"}");
  cmd->add_option("--scene", o->scene, "emulated: the simulator scene the devices see")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "emulated: the scene's seed")->capture_default_str();
  cmd->add_option("--frames", o->frames, "emulated: stereo frames rendered for the cameras")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--motor-faults", o->motor_faults,
                  "emulated: none, or silent=N (no reply after N commands), garbage=RATE, "
                  "drop=RATE, lost=PULSES")
      ->capture_default_str();
  cmd->add_option("--camera-freeze-at", o->camera_freeze_at,
                  "emulated: the right camera freezes at this frame (0 = never)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
