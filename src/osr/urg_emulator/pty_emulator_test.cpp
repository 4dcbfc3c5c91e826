// The driver against the emulator through a real pseudo-terminal: info, 100 scans identical to
// what the emulator sent, and recovery from every fault the emulator injects.

#include "osr/urg_emulator/pty_emulator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <thread>

#include "osr/lrf/scan_queue.hpp"
#include "osr/lrf/urg_driver.hpp"
#include "osr/synthetic/synthetic_room.hpp"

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
  synthetic::SyntheticRoom room;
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

TEST(PtyEmulatorTest, StreamsIntoAQueueOnItsOwnThreadUntilStopped) {
  Rig rig;
  lrf::UrgDriver driver(rig.driver_options());
  driver.connect();
  lrf::ScanQueue queue(8);
  std::thread streamer([&] {
    driver.stream({}, 0, [&](const lrf::Scan& s) {
      queue.push(s);
      return true;
    });
    queue.close();
  });
  std::vector<lrf::Scan> got;
  while (got.size() < 20) {
    std::optional<lrf::Scan> s = queue.pop(std::chrono::seconds(2));
    ASSERT_TRUE(s);
    got.push_back(std::move(*s));
  }
  driver.request_stop();
  streamer.join();
  for (std::size_t k = 1; k < got.size(); ++k)
    EXPECT_GT(got[k].device_time_ms, got[k - 1].device_time_ms);
  expect_all_intact({got, {}}, rig.emulator->log());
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

// Reads from `port` until `quiet` passes without a byte (or 2 s in all).
std::string read_until_quiet(lrf::SerialTransport& port, std::chrono::milliseconds quiet) {
  std::string got;
  char buffer[4096];
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < until) {
    std::size_t n = 0;
    if (port.read(buffer, sizeof buffer, quiet, &n) != lrf::IoStatus::kOk) break;
    got.append(buffer, n);
  }
  return got;
}

TEST(PtyEmulatorTest, ServesTheTrafficOfHokuyosCLibrary) {
  // The byte sequence urg_open() + get_distance send (SCIP2.md §10), checked the way that
  // library checks replies: echo equal to the command, a 3-character status, every sum.
  Rig rig;
  std::string error;
  std::unique_ptr<lrf::SerialPort> port = lrf::SerialPort::open(rig.path, {}, &error);
  ASSERT_TRUE(port) << error;
  const auto quiet = std::chrono::milliseconds(140);
  ASSERT_EQ(port->write("\n", quiet), lrf::IoStatus::kOk);
  EXPECT_EQ(read_until_quiet(*port, quiet), "");  // an empty line gets no answer
  port->write("QT\n", quiet);
  EXPECT_EQ(read_until_quiet(*port, quiet), "QT\n00P\n\n");
  port->write("PP\n", quiet);
  lrf::scip::FrameParser parser;
  parser.feed(read_until_quiet(*port, quiet));
  std::optional<lrf::scip::FrameParser::Event> pp = parser.next();
  ASSERT_TRUE(pp && pp->is_frame);
  EXPECT_EQ(pp->frame.echo, "PP");
  EXPECT_EQ(pp->frame.status_line, "00P");
  const lrf::scip::KeyValueResult kv = lrf::scip::decode_key_values(pp->frame);
  ASSERT_TRUE(kv.ok()) << kv.detail;
  UrgParameters params;
  EXPECT_EQ(lrf::scip::parameters_from_pp(kv.values, params), lrf::scip::DecodeError::kNone);
  // get_distance: MD without BM, 10 frames, then QT (terminated CR+LF here: also accepted).
  port->write("MD0044072501000\r\n", quiet);
  std::size_t frames = 0;
  bool first = true;
  char buffer[4096];
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  while (frames < 10 && std::chrono::steady_clock::now() < until) {
    std::size_t n = 0;
    if (port->read(buffer, sizeof buffer, quiet, &n) == lrf::IoStatus::kOk)
      parser.feed(std::string_view(buffer, n));
    while (auto e = parser.next()) {
      ASSERT_TRUE(e->is_frame);
      ASSERT_EQ(e->frame.echo, "MD0044072501000");
      if (first) {
        EXPECT_EQ(e->frame.status_line, "00P");
        EXPECT_TRUE(e->frame.lines.empty());
        first = false;
        continue;
      }
      const lrf::scip::ScanDecodeResult d =
          lrf::scip::decode_scan_frame(e->frame, {}, true, params);
      ASSERT_TRUE(d.ok()) << d.detail;
      EXPECT_EQ(d.scan.size(), 682u);
      ++frames;
    }
  }
  EXPECT_EQ(frames, 10u);
  port->write("QT\n", quiet);
  const std::string tail = read_until_quiet(*port, quiet);
  ASSERT_GE(tail.size(), 8u);
  EXPECT_EQ(tail.substr(tail.size() - 8), "QT\n00P\n\n");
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
