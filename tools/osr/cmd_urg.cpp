// osr urg: talk to a URG-04LX (or the emulator) over SCIP 2.0: its info and N scans.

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

// N scans from the device (MD stream, or BM+GD one at a time), faults reported on stderr.
std::vector<lrf::Scan> grab_scans(lrf::UrgDriver& driver, const UrgOptions& o) {
  driver.set_event_handler([](const lrf::DriverEvent& e) {
    std::fprintf(stderr, "osr urg: %s: %s\n", lrf::to_string(e.kind), e.detail.c_str());
  });
  driver.connect();
  std::vector<lrf::Scan> scans;
  if (o.single) {
    for (int k = 0; k < o.scans; ++k) scans.push_back(driver.single_scan());
  } else {
    driver.stream({}, static_cast<std::size_t>(o.scans), [&](const lrf::Scan& s) {
      scans.push_back(s);
      return true;
    });
  }
  driver.close();
  return scans;
}

void print_json(const UrgOptions& o, const lrf::UrgDriver& driver,
                const std::vector<lrf::Scan>& scans) {
  const lrf::DeviceInfo& info = driver.info();
  nlohmann::json out;
  out["info"] = {{"device", o.device},
                 {"version", info.version},
                 {"parameters", info.pp},
                 {"status", info.status}};
  out["scans"] = nlohmann::json::array();
  for (const lrf::Scan& s : scans) {
    const double host = std::chrono::duration<double>(s.host_time.time_since_epoch()).count();
    out["scans"].push_back({{"timestamp", s.device_time_ms},
                            {"host_time_s", host},
                            {"first_step", s.first_step},
                            {"last_step", s.last_step},
                            {"error_codes", s.error_count()},
                            {"ranges_mm", s.ranges_mm}});
  }
  out["stats"] = stats_json(driver.stats());
  std::printf("%s\n", out.dump().c_str());
}

void print_csv(const UrgParameters& p, const std::vector<lrf::Scan>& scans) {
  std::printf("timestamp_ms");
  for (int step = p.first_step; step <= p.last_step; ++step) std::printf(",step%d", step);
  std::printf("\n");
  for (const lrf::Scan& s : scans) {
    std::printf("%u", s.device_time_ms);
    for (std::uint16_t r : s.ranges_mm) std::printf(",%u", r);
    std::printf("\n");
  }
}

void print_text(const UrgOptions& o, const lrf::UrgDriver& driver,
                const std::vector<lrf::Scan>& scans) {
  const lrf::DeviceInfo& info = driver.info();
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
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const lrf::Scan& s = scans[k];
    const std::size_t front = static_cast<std::size_t>(p.front_step - s.first_step);
    std::printf("scan %zu: timestamp %u ms, %zu values, %zu error codes, front (step %d) %u mm\n",
                k, s.device_time_ms, s.size(), s.error_count(), p.front_step,
                front < s.size() ? s.ranges_mm[front] : 0u);
  }
  const lrf::DriverStats& st = driver.stats();
  std::printf("driver: %zu scans, %zu dropped, %zu checksum errors, %zu timeouts, %zu reconnects\n",
              st.scans, st.dropped_scans, st.checksum_errors, st.timeouts, st.reconnects);
}

void run(const UrgOptions& o) {
  lrf::UrgDriverOptions d;
  d.device = o.device;
  d.reply_timeout_s = o.timeout_s;
  d.scan_timeout_s = o.timeout_s;
  d.max_reconnect_attempts = 10;
  lrf::UrgDriver driver(d);
  const std::vector<lrf::Scan> scans = grab_scans(driver, o);
  if (o.json)
    print_json(o, driver, scans);
  else if (o.csv)
    print_csv(driver.info().parameters, scans);
  else
    print_text(o, driver, scans);
}

}  // namespace

void add_urg_command(CLI::App& app) {
  auto o = std::make_shared<UrgOptions>();
  CLI::App* cmd = app.add_subcommand("urg", "Read the info and scans of a URG-04LX over SCIP 2.0");
  cmd->add_option("--device", o->device,
                  "serial port of the URG (e.g. /dev/ttyACM0, or the "
                  "emulator's pty)")
      ->required();
  cmd->add_option("--scans", o->scans, "number of scans to print")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  cmd->add_flag("--single", o->single, "single GD scans (BM + GD) instead of an MD stream");
  cmd->add_option("--timeout", o->timeout_s, "seconds to wait for a reply or a scan")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  auto* json = cmd->add_flag("--json", o->json, "print {\"info\", \"scans\", \"stats\"} as JSON");
  cmd->add_flag("--csv", o->csv, "print one CSV row per scan: timestamp_ms, ranges_mm…")
      ->excludes(json);
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
