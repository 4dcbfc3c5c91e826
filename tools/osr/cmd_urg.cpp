// osr urg: talk to a URG-04LX (or the emulator) over SCIP 2.0: its info and N scans.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "osr/lrf/urg_driver.hpp"

namespace osr::tools {
namespace {

struct UrgOptions {
  std::string device;
  int scans = 1;
  bool single = false;
  bool json = false;
  bool csv = false;
  double timeout_s = 1.0;
};

nlohmann::json stats_json(const lrf::DriverStats& s) {
  return {{"scans", s.scans},
          {"dropped_scans", s.dropped_scans},
          {"checksum_errors", s.checksum_errors},
          {"malformed_frames", s.malformed_frames},
          {"error_statuses", s.error_statuses},
          {"timeouts", s.timeouts},
          {"disconnects", s.disconnects},
          {"reconnects", s.reconnects}};
}

// Set by SIGINT/SIGTERM during an unlimited stream: the stream ends and QT is sent.
std::atomic<bool> g_urg_stop{false};
extern "C" void on_urg_signal(int) { g_urg_stop = true; }

nlohmann::json urg_scan_json(const lrf::Scan& s) {
  const double host = std::chrono::duration<double>(s.host_time.time_since_epoch()).count();
  return {{"timestamp", s.device_time_ms},  {"host_time_s", host},
          {"first_step", s.first_step},     {"last_step", s.last_step},
          {"error_codes", s.error_count()}, {"ranges_mm", s.ranges_mm}};
}

nlohmann::json urg_info_json(const UrgOptions& o, const lrf::DeviceInfo& info) {
  return {{"device", o.device},
          {"version", info.version},
          {"parameters", info.pp},
          {"status", info.status}};
}

void print_info_text(const UrgOptions& o, const lrf::DeviceInfo& info) {
  const UrgParameters& p = info.parameters;
  std::printf("device: %s\n", o.device.c_str());
  for (const auto& [key, value] : info.version)
    std::printf("  %s: %s\n", key.c_str(), value.c_str());
  std::printf(
      "parameters: DMIN %d mm, DMAX %d mm, ARES %d, AMIN %d, AMAX %d, AFRT %d, SCAN %d rpm\n",
      p.min_range_mm, p.max_range_mm, p.angular_resolution, p.first_step, p.last_step, p.front_step,
      p.scan_rpm);
  for (const auto& [key, value] : info.status)
    std::printf("  %s: %s\n", key.c_str(), value.c_str());
}

void print_scan_text(const UrgParameters& p, std::size_t k, const lrf::Scan& s) {
  const std::size_t front = static_cast<std::size_t>(p.front_step - s.first_step);
  std::printf("scan %zu: timestamp %u ms, %zu values, %zu error codes, front (step %d) %u mm\n", k,
              s.device_time_ms, s.size(), s.error_count(), p.front_step,
              front < s.size() ? s.ranges_mm[front] : 0u);
}

void print_csv_header(const UrgParameters& p) {
  std::printf("timestamp_ms");
  for (int step = p.first_step; step <= p.last_step; ++step) std::printf(",step%d", step);
  std::printf("\n");
}

void print_csv_row(const lrf::Scan& s) {
  std::printf("%u", s.device_time_ms);
  for (std::uint16_t r : s.ranges_mm) std::printf(",%u", r);
  std::printf("\n");
}

// The scans of `o` from the device, each printed as it arrives (CSV rows, text lines, or with
// --json and --scans 0 one JSON object per line); a counted --json prints one object at the
// end. A fatal error ends the run after what was received is written.
void run(const UrgOptions& o) {
  lrf::UrgDriverOptions d;
  d.device = o.device;
  d.reply_timeout_s = o.timeout_s;
  d.scan_timeout_s = o.timeout_s;
  d.max_reconnect_attempts = 10;
  lrf::UrgDriver driver(d);
  driver.set_event_handler([](const lrf::DriverEvent& e) {
    std::fprintf(stderr, "osr urg: %s: %s\n", lrf::to_string(e.kind), e.detail.c_str());
  });
  if (o.scans == 0) {  // ^C ends an unlimited stream cleanly, from the start on
    std::signal(SIGINT, on_urg_signal);
    std::signal(SIGTERM, on_urg_signal);
  }
  const bool json_lines = o.json && o.scans == 0;
  const bool one_json = o.json && !json_lines;
  driver.connect();
  const lrf::DeviceInfo& info = driver.info();
  if (o.csv) print_csv_header(info.parameters);
  if (!o.json && !o.csv) print_info_text(o, info);
  if (json_lines)
    std::printf("%s\n", nlohmann::json{{"info", urg_info_json(o, info)}}.dump().c_str());
  std::fflush(stdout);
  nlohmann::json kept = nlohmann::json::array();  // a counted --json's scans
  std::size_t received = 0;
  const auto on_scan = [&](const lrf::Scan& s) {
    if (one_json)
      kept.push_back(urg_scan_json(s));
    else if (json_lines)
      std::printf("%s\n", nlohmann::json{{"scan", urg_scan_json(s)}}.dump().c_str());
    else if (o.csv)
      print_csv_row(s);
    else
      print_scan_text(info.parameters, received, s);
    std::fflush(stdout);
    ++received;
    return !g_urg_stop;
  };
  std::string fatal;
  try {
    if (o.single) {
      for (int k = 0; (o.scans == 0 || k < o.scans) && !g_urg_stop; ++k)
        on_scan(driver.single_scan());
    } else {
      driver.stream({}, static_cast<std::size_t>(o.scans), on_scan);
    }
  } catch (const lrf::DeviceError& e) {
    fatal = e.what();
  }
  driver.close();
  if (one_json) {
    nlohmann::json out;
    out["info"] = urg_info_json(o, info);
    out["scans"] = kept;
    out["stats"] = stats_json(driver.stats());
    std::printf("%s\n", out.dump().c_str());
  } else if (json_lines) {
    std::printf("%s\n", nlohmann::json{{"stats", stats_json(driver.stats())}}.dump().c_str());
  } else if (!o.csv) {
    const lrf::DriverStats& st = driver.stats();
    std::printf(
        "driver: %zu scans, %zu dropped, %zu checksum errors, %zu timeouts, %zu reconnects\n",
        st.scans, st.dropped_scans, st.checksum_errors, st.timeouts, st.reconnects);
  }
  std::fflush(stdout);
  if (!fatal.empty())
    throw lrf::DeviceError(fatal + " (after " + std::to_string(received) + " scans, written)");
}

}  // namespace

void add_urg_command(CLI::App& app) {
  auto o = std::make_shared<UrgOptions>();
  CLI::App* cmd = app.add_subcommand("urg", "Read the info and scans of a URG-04LX over SCIP 2.0");
  cmd->add_option("--device", o->device,
                  "serial port of the URG (e.g. /dev/ttyACM0, or the "
                  "emulator's pty)")
      ->required();
  cmd->add_option("--scans", o->scans,
                  "number of scans to print; 0: stream until ^C, each printed as it arrives")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_flag("--single", o->single, "single GD scans (BM + GD) instead of an MD stream");
  cmd->add_option("--timeout", o->timeout_s, "seconds to wait for a reply or a scan")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  auto* json = cmd->add_flag("--json", o->json,
                             "print {\"info\", \"scans\", \"stats\"} as JSON; with --scans 0 "
                             "one object per line: {\"info\"}, {\"scan\"}…, {\"stats\"}");
  cmd->add_flag("--csv", o->csv, "print one CSV row per scan: timestamp_ms, ranges_mm…")
      ->excludes(json);
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
