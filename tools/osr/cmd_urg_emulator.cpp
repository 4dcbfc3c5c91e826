// osr urg-emulator: a URG-04LX on a pseudo-terminal, answering SCIP 2.0 with ranges of a
// synthetic room or of a simulator scene, with optional faults.

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "commands.hpp"
#include "head_options.hpp"
#include "osr/io/config_error.hpp"
#include "osr/sim/scene.hpp"
#include "osr/synthetic/synthetic_room.hpp"
#include "osr/urg_emulator/pty_emulator.hpp"
#include "osr/urg_emulator/simulated_scene_source.hpp"

namespace osr::tools {
namespace {

// Set by SIGINT/SIGTERM: a signal handler can only reach a flag of static storage.
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop = true; }

struct EmulatorCliOptions {
  std::string scene = "default";
  std::string faults = "none";
  double period_ms = 100.0;
  std::string link;
  double duration_s = 0.0;
  std::uint64_t fault_seed = 1;
  bool scip1 = false;
  HeadOptions head;  // --config, --angles/--pulses: the head for a simulator scene
};

// The range source of --scene: "default" or a seed → the synthetic room; a simulator scene
// name, optionally ":SEED" → that scene seen by the head at --angles.
std::unique_ptr<urg_emulator::RangeSource> make_source(const EmulatorCliOptions& o) {
  auto bad_scene = [&] {
    std::string names;
    for (const std::string& n : sim::scene_names()) names += (names.empty() ? "" : ", ") + n;
    return CLI::ValidationError("--scene",
                                "expected 'default', a seed > 0 or NAME[:SEED] of a "
                                "simulator scene (" +
                                    names + "), got '" + o.scene + "'");
  };
  auto parse_seed = [&](const std::string& text) {
    try {
      std::size_t used = 0;
      const std::uint64_t seed = std::stoull(text, &used);
      if (used == text.size() && seed > 0 && text[0] != '-') return seed;
    } catch (const std::exception&) {
    }
    throw bad_scene();
  };
  if (o.scene == "default") return std::make_unique<synthetic::SyntheticRoom>();
  if (!o.scene.empty() && o.scene[0] >= '0' && o.scene[0] <= '9') {
    synthetic::SyntheticRoomOptions room;
    room.seed = parse_seed(o.scene);
    return std::make_unique<synthetic::SyntheticRoom>(room);
  }
  const std::size_t colon = o.scene.find(':');
  const std::string name = o.scene.substr(0, colon);
  const std::uint64_t seed = colon == std::string::npos ? 1 : parse_seed(o.scene.substr(colon + 1));
  const auto& names = sim::scene_names();
  if (std::find(names.begin(), names.end(), name) == names.end()) throw bad_scene();
  const geometry::HeadGeometry head = o.head.load_head();
  return std::make_unique<urg_emulator::SimulatedSceneSource>(sim::make_named_scene(name, seed),
                                                              head.kinematics, o.head.angles(head),
                                                              sim::UrgErrorModel{}, seed);
}

void run(const EmulatorCliOptions& o) {
  const std::unique_ptr<urg_emulator::RangeSource> source = make_source(o);
  std::string error;
  urg_emulator::PtyEmulatorOptions options;
  options.faults = urg_emulator::parse_faults(o.faults, &error);
  if (!error.empty()) throw CLI::ValidationError("--faults", error);
  options.scan_period_s = o.period_ms * 1e-3;
  if (!o.link.empty() && std::filesystem::exists(std::filesystem::symlink_status(o.link)))
    throw io::InputError(o.link, "", "already exists (the emulator makes --link itself)");
  options.link = o.link;
  options.fault_seed = o.fault_seed;
  options.boot_scip1 = o.scip1;
  options.max_log = 0;
  urg_emulator::PtyEmulator emulator(options, *source);
  const std::string path = emulator.open();
  std::printf("%s\n", path.c_str());
  std::fflush(stdout);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::thread timer;
  std::atomic<bool> done{false};
  if (o.duration_s > 0) {
    timer = std::thread([&] {
      const auto until = std::chrono::steady_clock::now() +
                         std::chrono::microseconds(static_cast<long long>(o.duration_s * 1e6));
      while (!done && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      g_stop = true;
    });
  }
  emulator.run(g_stop);
  done = true;
  if (timer.joinable()) timer.join();
  const urg_emulator::EmulatorCounters c = emulator.counters();
  std::fprintf(stderr,
               "osr urg-emulator: %zu commands, %zu scan frames, faults: %zu checksum, %zu dropped "
               "bytes, %zu hang-ups, %zu stalls\n",
               c.commands, c.frames, c.checksum_faults, c.dropped_bytes, c.hangups, c.stalls);
}

}  // namespace

void add_urg_emulator_command(CLI::App& app) {
  auto o = std::make_shared<EmulatorCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "urg-emulator",
      "Emulate a URG-04LX on a pseudo-terminal (prints its path on the first line), until ^C");
  cmd->add_option("--scene", o->scene,
                  "'default' room, a seed (> 0) for a random room, or a simulator scene "
                  "NAME[:SEED] (street, street-sunny, …) seen by the head at --angles")
      ->capture_default_str();
  cmd->add_option("--faults", o->faults,
                  "none, or NAME=VALUE,...: checksum=RATE, drop=RATE (a byte lost per frame), "
                  "hangup=N (unplug after every N scans), hangup_s=S, slow=S (reply delay), "
                  "stall=N, stall_s=S")
      ->capture_default_str();
  cmd->add_option("--period-ms", o->period_ms, "milliseconds per scan (the device: 100)")
      ->check(CLI::Range(1.0, 10000.0))
      ->capture_default_str();
  cmd->add_option("--link", o->link,
                  "keep a symlink at PATH to the current pty (stable across hang-ups); printed "
                  "instead of the pty");
  cmd->add_option("--duration", o->duration_s, "stop after this many seconds (0 = until ^C)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--fault-seed", o->fault_seed, "seed of the fault injection")
      ->capture_default_str();
  o->head.add_to(*cmd);
  cmd->add_flag("--scip1", o->scip1, "power on speaking SCIP 1.1 (the host must send SCIP2.0)");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
