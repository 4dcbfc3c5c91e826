// osr urg-emulator: a URG-04LX on a pseudo-terminal, answering SCIP 2.0 with ranges of a
// synthetic room, with optional faults.

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "commands.hpp"
#include "osr/io/config_error.hpp"
#include "osr/urg_emulator/pty_emulator.hpp"
#include "osr/urg_emulator/synthetic_room.hpp"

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
};

void run(const EmulatorCliOptions& o) {
  urg_emulator::SyntheticRoomOptions room_options;
  if (o.scene != "default") {
    try {
      std::size_t used = 0;
      room_options.seed = std::stoull(o.scene, &used);
      if (used != o.scene.size() || room_options.seed == 0) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw CLI::ValidationError("--scene",
                                 "expected 'default' or a seed > 0, got '" + o.scene + "'");
    }
  }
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
  urg_emulator::SyntheticRoom room(room_options);
  urg_emulator::PtyEmulator emulator(options, room);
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
  cmd->add_option("--scene", o->scene, "'default' room, or a seed (> 0) for a random room")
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
  cmd->add_flag("--scip1", o->scip1, "power on speaking SCIP 1.1 (the host must send SCIP2.0)");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
