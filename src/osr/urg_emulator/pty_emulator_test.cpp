// The driver against the emulator through a real pseudo-terminal: info, 100 scans identical to
// what the emulator sent, and recovery from every fault the emulator injects.

#include "osr/urg_emulator/pty_emulator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <thread>

#include "osr/lrf/urg_driver.hpp"
#include "osr/urg_emulator/synthetic_room.hpp"

namespace osr::urg_emulator {
namespace {

constexpr double kTestPeriod = 0.01;  // s per scan: 10× the device's rate keeps tests short

std::string unique_link() {
  static int n = 0;
  return (std::filesystem::temp_directory_path() /
          ("osr_urg_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++)))
      .string();
}

// An emulator serving on its own thread for the lifetime of the rig.
struct Rig {
  explicit Rig(FaultOptions faults = {}, std::uint64_t seed = 1, bool scip1 = false) {
    PtyEmulatorOptions o;
    o.boot_scip1 = scip1;
    o.scan_period_s = kTestPeriod;
    o.link = unique_link();
    o.faults = faults;
    o.fault_seed = seed;
    emulator = std::make_unique<PtyEmulator>(o, room);
    path = emulator->open();
    thread = std::thread([this] { emulator->run(stop); });
  }
  ~Rig() {
    stop = true;
    thread.join();
  }
  lrf::UrgDriverOptions driver_options() const {
    lrf::UrgDriverOptions d;
    d.device = path;
    d.reply_timeout_s = 0.5;
    d.scan_timeout_s = 0.2;
    d.reconnect_initial_s = 0.02;
    d.reconnect_max_s = 0.2;
    d.max_reconnect_attempts = 40;
    return d;
  }
  SyntheticRoom room;
  std::unique_ptr<PtyEmulator> emulator;
  std::string path;
  std::atomic<bool> stop{false};
  std::thread thread;
};

struct Received {
  std::vector<lrf::Scan> scans;
  std::vector<lrf::DriverEvent> events;
  std::size_t count(lrf::DriverEventKind kind) const {
    std::size_t n = 0;
    for (const auto& e : events) n += e.kind == kind;
    return n;
  }
};

Received stream(Rig& rig, std::size_t n, lrf::UrgDriver* driver_out = nullptr,
                lrf::DriverStats* stats = nullptr) {
  Received got;
  lrf::UrgDriver driver(rig.driver_options());
  driver.set_event_handler([&](const lrf::DriverEvent& e) { got.events.push_back(e); });
  driver.connect();
  driver.stream({}, n, [&](const lrf::Scan& s) {
    got.scans.push_back(s);
    return true;
  });
  if (stats) *stats = driver.stats();
  (void)driver_out;
  return got;
}

// Every delivered scan must be one the emulator sent without a fault, value for value.
void expect_all_intact(const Received& got, const std::vector<LoggedScan>& log) {
  std::multimap<std::uint32_t, const LoggedScan*> by_time;
  for (const LoggedScan& l : log) by_time.emplace(l.scan.timestamp_ms, &l);
  for (const lrf::Scan& s : got.scans) {
    bool found = false;
    const auto [lo, hi] = by_time.equal_range(s.device_time_ms);
    for (auto it = lo; it != hi; ++it)
      if (!it->second->faulted && it->second->scan.values == s.ranges_mm) found = true;
    EXPECT_TRUE(found) << "scan at " << s.device_time_ms << " ms is not an intact sent scan";
  }
}

TEST(PtyEmulatorTest, DriverReadsInfoAnd100ScansExactlyAsSent) {
  Rig rig;
  lrf::UrgDriver driver(rig.driver_options());
  driver.connect();
  const lrf::DeviceInfo& info = driver.info();
  EXPECT_EQ(info.version.at("PROD"), "SOKUIKI Sensor URG-04LX-UG01(Simple-URG)");
  EXPECT_EQ(info.version.at("SERI"), "H1510998");
  EXPECT_EQ(info.status.at("STAT"), "Stable 000 no error.");
  EXPECT_EQ(info.parameters.first_step, 44);
  EXPECT_EQ(info.parameters.last_step, 725);
  EXPECT_EQ(info.parameters.scan_rpm, 600);
  std::vector<lrf::Scan> scans;
  const std::size_t n = driver.stream({}, 100, [&](const lrf::Scan& s) {
    scans.push_back(s);
    return true;
  });
  EXPECT_EQ(n, 100u);
  const std::vector<LoggedScan> log = rig.emulator->log();
  ASSERT_GE(log.size(), 100u);
  ASSERT_EQ(scans.size(), 100u);
  for (std::size_t k = 0; k < 100; ++k) {
    EXPECT_EQ(scans[k].ranges_mm, log[k].scan.values) << k;
    EXPECT_EQ(scans[k].device_time_ms, log[k].scan.timestamp_ms) << k;
    EXPECT_EQ(scans[k].size(), 682u);
  }
  EXPECT_EQ(driver.stats().dropped_scans, 0u);
  EXPECT_EQ(driver.stats().reconnects, 0u);
  // A single GD scan too (BM first).
  const lrf::Scan one = driver.single_scan();
  EXPECT_EQ(one.size(), 682u);
  EXPECT_GT(one.error_count(), 0u);
  EXPECT_LT(one.error_count(), 100u);
}

TEST(PtyEmulatorTest, DriverSwitchesASensorBootedInScip11) {
  Rig rig({}, 1, true);
  const Received got = stream(rig, 5);
  EXPECT_EQ(got.scans.size(), 5u);
  EXPECT_TRUE(got.events.empty());
}

TEST(PtyEmulatorTest, ChecksumErrorsAreReportedAndTheirScansDropped) {
  FaultOptions f;
  f.checksum_error_rate = 0.2;
  Rig rig(f);
  lrf::DriverStats stats;
  const Received got = stream(rig, 60, nullptr, &stats);
  EXPECT_EQ(got.scans.size(), 60u);
  EXPECT_GT(got.count(lrf::DriverEventKind::kChecksumError), 0u);
  // Each faulted frame sent before the last scan delivered is one dropped scan (later ones
  // were in flight when the driver sent QT).
  const std::vector<LoggedScan> log = rig.emulator->log();
  std::size_t faulted_before = 0;
  for (const LoggedScan& l : log) {
    if (l.scan.timestamp_ms > got.scans.back().device_time_ms) break;
    faulted_before += l.faulted;
  }
  EXPECT_GT(faulted_before, 0u);
  EXPECT_EQ(stats.dropped_scans, faulted_before);
  EXPECT_EQ(stats.checksum_errors, faulted_before);
  expect_all_intact(got, log);
}

TEST(PtyEmulatorTest, DroppedBytesNeverGiveHalfScans) {
  FaultOptions f;
  f.drop_byte_rate = 0.25;
  Rig rig(f, 7);
  lrf::DriverStats stats;
  const Received got = stream(rig, 60, nullptr, &stats);
  EXPECT_EQ(got.scans.size(), 60u);
  EXPECT_GT(rig.emulator->counters().dropped_bytes, 0u);
  EXPECT_GT(stats.dropped_scans, 0u);
  expect_all_intact(got, rig.emulator->log());
}

TEST(PtyEmulatorTest, UnpluggedDeviceIsReportedAndReconnected) {
  FaultOptions f;
  f.hangup_after_scans = 25;
  f.hangup_s = 0.15;
  Rig rig(f);
  lrf::DriverStats stats;
  const Received got = stream(rig, 60, nullptr, &stats);
  EXPECT_EQ(got.scans.size(), 60u);
  EXPECT_GE(rig.emulator->counters().hangups, 2u);
  EXPECT_GE(got.count(lrf::DriverEventKind::kDisconnected), 2u);
  EXPECT_GE(got.count(lrf::DriverEventKind::kReconnected), 2u);
  expect_all_intact(got, rig.emulator->log());
}

TEST(PtyEmulatorTest, StalledStreamTimesOutAndRecovers) {
  FaultOptions f;
  f.stall_after_scans = 30;
  f.stall_s = 0.3;
  Rig rig(f);
  lrf::DriverStats stats;
  const Received got = stream(rig, 50, nullptr, &stats);
  EXPECT_EQ(got.scans.size(), 50u);
  EXPECT_GE(got.count(lrf::DriverEventKind::kTimeout), 1u);
  EXPECT_GE(stats.reconnects, 1u);
  expect_all_intact(got, rig.emulator->log());
}

TEST(PtyEmulatorTest, SlowRepliesWithinTheTimeoutAreServedAndBeyondItFailCleanly) {
  FaultOptions f;
  f.slow_reply_s = 0.1;
  {
    Rig rig(f);
    const Received got = stream(rig, 10);
    EXPECT_EQ(got.scans.size(), 10u);
  }
  f.slow_reply_s = 0.6;  // beyond the 0.5 s reply timeout
  Rig rig(f);
  lrf::UrgDriver driver(rig.driver_options());
  EXPECT_THROW(driver.connect(), lrf::DriverError);
}

TEST(PtyEmulatorTest, DeviceGoneForGoodEndsTheStreamWithAnError) {
  auto rig = std::make_unique<Rig>();
  lrf::UrgDriverOptions o = rig->driver_options();
  o.max_reconnect_attempts = 3;
  lrf::UrgDriver driver(o);
  driver.connect();
  std::size_t seen = 0;
  EXPECT_THROW(driver.stream({}, 0,
                             [&](const lrf::Scan&) {
                               if (++seen == 5) rig.reset();  // the emulator and its pty go away
                               return true;
                             }),
               lrf::DriverError);
  EXPECT_EQ(seen, 5u);
  EXPECT_FALSE(driver.connected());
}

TEST(PtyEmulatorTest, MissingDeviceIsAnError) {
  lrf::UrgDriverOptions o;
  o.device = "/nonexistent/ttyACM9";
  lrf::UrgDriver driver(o);
  try {
    driver.connect();
    FAIL() << "no error";
  } catch (const lrf::DriverError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/ttyACM9: No such file or directory");
  }
}

TEST(PtyEmulatorTest, FaultSpecParses) {
  std::string error;
  const FaultOptions f = parse_faults("checksum=0.1,drop=0.05,hangup=40,slow=0.2,stall=9", &error);
  EXPECT_EQ(error, "");
  EXPECT_DOUBLE_EQ(f.checksum_error_rate, 0.1);
  EXPECT_DOUBLE_EQ(f.drop_byte_rate, 0.05);
  EXPECT_EQ(f.hangup_after_scans, 40);
  EXPECT_DOUBLE_EQ(f.slow_reply_s, 0.2);
  EXPECT_EQ(f.stall_after_scans, 9);
  parse_faults("checksum=2", &error);
  EXPECT_EQ(error, "checksum rate must be in [0, 1]");
  parse_faults("bogus=1", &error);
  EXPECT_NE(error.find("unknown fault 'bogus'"), std::string::npos);
  parse_faults("drop", &error);
  EXPECT_EQ(error, "fault 'drop' is not NAME=NUMBER");
}

}  // namespace
}  // namespace osr::urg_emulator
