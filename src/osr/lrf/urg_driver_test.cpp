#include "osr/lrf/urg_driver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/lrf/fake_serial_transport.hpp"

namespace osr::lrf {
namespace {

using testing::FakeFault;
using testing::FakeUrgPeer;

// What the fake device measures: a range that grows with the step and changes from scan to
// scan (so that a scan delivered can be told from its neighbours), with an error code (< DMIN)
// on every 50th step.
std::uint16_t range_mm(int step, std::uint64_t scan_index) {
  if (step % 50 == 0) return 7;  // "the steps before and after also have errors"
  return static_cast<std::uint16_t>(300 + 4 * step + 11 * (scan_index % 64));
}

constexpr std::uint32_t kScanPeriodMs = 100;  // a URG-04LX's SCAN of 600 rpm

// Small timeouts, so that a lost reply costs milliseconds; no back-off, so that a re-open is
// immediate (the back-off test sets its own).
UrgDriverOptions fast_options() {
  UrgDriverOptions o;
  o.device = "fake-urg";
  o.reply_timeout_s = 0.02;
  o.scan_timeout_s = 0.01;
  o.reconnect_initial_s = 0.0;
  o.reconnect_max_s = 0.0;
  o.max_reconnect_attempts = 3;
  return o;
}

// A fake device and a driver on it that records its events (the driver is destroyed first).
struct Rig {
  FakeUrgPeer peer;
  std::vector<DriverEvent> events;
  std::optional<UrgDriver> driver_;
  explicit Rig(UrgParameters parameters = {}) : peer(std::move(parameters)) {
    peer.set_ranges(range_mm);
  }
  UrgDriver& driver(UrgDriverOptions o = fast_options()) {
    driver_.emplace(std::move(o), peer.opener());
    driver_->set_event_handler([this](const DriverEvent& e) { events.push_back(e); });
    return *driver_;
  }
  std::vector<DriverEventKind> event_kinds() const {
    std::vector<DriverEventKind> out;
    for (const DriverEvent& e : events) out.push_back(e.kind);
    return out;
  }
};

// The message of what `f` throws (the driver's errors are runtime_errors), or "(no error)".
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Checks that `scan` holds the device's scan number `scan_index` of steps first..last.
void expect_scan_of(const Scan& scan, std::uint64_t scan_index, int first, int last) {
  ASSERT_EQ(scan.size(), static_cast<std::size_t>(last - first + 1));
  EXPECT_EQ(scan.first_step, first);
  EXPECT_EQ(scan.device_time_ms, scan_index * kScanPeriodMs);
  for (std::size_t k = 0; k < scan.size(); ++k)
    ASSERT_EQ(scan.ranges_mm[k], range_mm(first + static_cast<int>(k), scan_index))
        << "value " << k << " of scan " << scan_index;
}

// ---- Connecting ---------------------------------------------------------------------------

TEST(UrgDriverTest, ConnectAsksQtVvPpIiAndParsesTheInfo) {
  UrgParameters p;
  p.max_range_mm = 4000;  // not the default: the driver must take PP's value
  p.scan_rpm = 600;
  Rig rig(p);
  UrgDriver& driver = rig.driver();
  driver.connect();
  EXPECT_TRUE(driver.connected());
  EXPECT_EQ(rig.peer.commands(), (std::vector<std::string>{"QT", "VV", "PP", "II"}));
  const DeviceInfo& info = driver.info();
  EXPECT_EQ(info.version.at("PROD"), "SOKUIKI Sensor URG-04LX-UG01(Simple-URG)");
  EXPECT_EQ(info.version.at("SERI"), "H1510998");
  EXPECT_EQ(info.pp.at("DMAX"), "4000");
  EXPECT_EQ(info.parameters.max_range_mm, 4000);
  EXPECT_EQ(info.parameters.first_step, 44);
  EXPECT_EQ(info.parameters.last_step, 725);
  EXPECT_EQ(info.parameters.front_step, 384);
  EXPECT_EQ(info.parameters.angular_resolution, 1024);
  EXPECT_EQ(info.status.at("STAT"), "Sensor works well.");
  EXPECT_EQ(info.status.at("LASR"), "OFF");
}

TEST(UrgDriverTest, ConnectSwitchesADeviceThatBootsInScip11) {
  Rig rig;
  rig.peer.boot_in_scip1();
  UrgDriver& driver = rig.driver();
  driver.connect();
  EXPECT_EQ(rig.peer.commands(),
            (std::vector<std::string>{"QT", "SCIP2.0", "QT", "VV", "PP", "II"}));
  EXPECT_EQ(driver.info().parameters.scan_rpm, 600);
}

TEST(UrgDriverTest, TransportThatCannotOpenGivesItsError) {
  Rig rig;
  rig.peer.fail_opens(1);
  UrgDriver& driver = rig.driver();
  EXPECT_EQ(error_of([&] { driver.connect(); }), FakeUrgPeer::kOpenError);
  EXPECT_FALSE(driver.connected());
  EXPECT_TRUE(rig.peer.commands().empty());
}

TEST(UrgDriverTest, OpenerWithoutAReasonIsReportedAsCannotOpen) {
  UrgDriver driver(fast_options(), [](std::string*) { return nullptr; });
  EXPECT_EQ(error_of([&] { driver.connect(); }), "fake-urg: cannot open");
}

TEST(UrgDriverTest, SerialDeviceThatDoesNotExistNamesThePath) {
  UrgDriverOptions o = fast_options();
  o.device = "/nonexistent/ttyACM9";
  UrgDriver driver(o);  // the real SerialPort opener
  const std::string error = error_of([&] { driver.connect(); });
  EXPECT_TRUE(contains(error, "/nonexistent/ttyACM9")) << error;
  EXPECT_TRUE(contains(error, "No such file")) << error;
}

TEST(UrgDriverTest, DeviceThatNeverAnswersFailsToConnectWithATimeout) {
  Rig rig;
  rig.peer.fail_next("QT", FakeFault::kNoReply);       // the SCIP 1.1 / 2.0 probe
  rig.peer.fail_next("SCIP2.0", FakeFault::kNoReply);  // and the switch
  UrgDriver& driver = rig.driver();
  const std::string error = error_of([&] { driver.connect(); });
  EXPECT_TRUE(contains(error, "no reply (timeout)")) << error;
  EXPECT_FALSE(driver.connected());
}

TEST(UrgDriverTest, CorruptPpReplyFailsTheConnectNamingPp) {
  Rig rig;
  rig.peer.fail_next("PP", FakeFault::kBadChecksum);
  UrgDriver& driver = rig.driver();
  const std::string error = error_of([&] { driver.connect(); });
  EXPECT_TRUE(contains(error, "PP reply")) << error;
  EXPECT_TRUE(contains(error, scip::to_string(scip::DecodeError::kBadChecksum))) << error;
  EXPECT_FALSE(driver.connected());
}

TEST(UrgDriverTest, DeviceVanishingWhileConnectingIsReported) {
  Rig rig;
  rig.peer.fail_next("VV", FakeFault::kHangUp);
  UrgDriver& driver = rig.driver();
  const std::string error = error_of([&] { driver.connect(); });
  EXPECT_TRUE(contains(error, "vanished")) << error;
  EXPECT_FALSE(driver.connected());
}

TEST(UrgDriverTest, OptionsThatCannotWorkAreNamedByValidate) {
  EXPECT_EQ(fast_options().validate(), "");
  UrgDriverOptions o = fast_options();
  o.reply_timeout_s = 0;
  EXPECT_TRUE(contains(o.validate(), "reply_timeout_s"));
  o = fast_options();
  o.reconnect_initial_s = 0.5;
  o.reconnect_max_s = 0.1;
  EXPECT_TRUE(contains(o.validate(), "reconnect"));
  o = fast_options();
  o.max_reconnect_attempts = 0;
  EXPECT_TRUE(contains(o.validate(), "max_reconnect_attempts"));
  o = fast_options();
  o.baud = 1234;
  EXPECT_TRUE(contains(o.validate(), "baud"));
}

// ---- Single scans -------------------------------------------------------------------------

TEST(UrgDriverTest, SingleScanSendsBmThenGdAndDecodesTheRanges) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  driver.connect();
  const Scan scan = driver.single_scan();
  const std::vector<std::string>& c = rig.peer.commands();
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c[c.size() - 2], "BM");
  EXPECT_EQ(c.back(), "GD0044072501");
  expect_scan_of(scan, 0, 44, 725);
  EXPECT_EQ(scan.last_step, 725);
  // Steps 50, 100, …, 700 carry an error code: 14 of them.
  EXPECT_EQ(scan.error_count(), 14u);
  EXPECT_TRUE(scan.is_error(50 - 44));
  EXPECT_DOUBLE_EQ(scan.range_m(0), range_mm(44, 0) * 1e-3);
  EXPECT_EQ(driver.stats().scans, 1u);
  EXPECT_EQ(driver.stats().dropped_scans, 0u);
  EXPECT_TRUE(rig.events.empty());
}

TEST(UrgDriverTest, SingleScanConnectsByItself) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  const Scan scan = driver.single_scan();
  EXPECT_TRUE(driver.connected());
  EXPECT_EQ(rig.peer.opens(), 1);
  expect_scan_of(scan, 0, 44, 725);
}

TEST(UrgDriverTest, ScansCarryTheRangeLimitsThatPpReported) {
  UrgParameters p;
  p.min_range_mm = 60;
  p.max_range_mm = 1500;
  Rig rig(p);
  UrgDriver& driver = rig.driver();
  const Scan scan = driver.single_scan();
  EXPECT_EQ(scan.min_range_mm, 60);
  EXPECT_EQ(scan.max_range_mm, 1500);
  // Step 400 measures 300 + 1600 = 1900 mm, beyond this device's DMAX.
  EXPECT_TRUE(std::isnan(scan.range_m(400 - 44)));
}

TEST(UrgDriverTest, ClusteredTwoCharacterScanDecodes) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  scip::ScanRequest r;
  r.start_step = 100;
  r.end_step = 198;
  r.cluster = 3;
  r.encoding = scip::Encoding::kTwoChar;
  const Scan scan = driver.single_scan(r);
  EXPECT_EQ(rig.peer.commands().back(), "GS0100019803");
  ASSERT_EQ(scan.size(), 33u);  // 99 steps in clusters of 3
  EXPECT_EQ(scan.cluster, 3);
  EXPECT_EQ(scan.step(32), 196);
  // Ranges rise with the step, so a cluster reports its first step, except where that step
  // is the error code of every 50th step: then the next one.
  for (std::size_t k = 0; k < scan.size(); ++k) {
    const int first = scan.step(k);
    const int expected = first % 50 == 0 ? first + 1 : first;
    EXPECT_EQ(scan.ranges_mm[k], range_mm(expected, 0)) << "cluster " << k;
  }
}

TEST(UrgDriverTest, SingleScanAfterAChecksumErrorAsksAgainOnTheSamePort) {
  Rig rig;
  rig.peer.fail_next("GD", FakeFault::kBadChecksum);
  UrgDriver& driver = rig.driver();
  driver.connect();
  const Scan scan = driver.single_scan();
  expect_scan_of(scan, 1, 44, 725);  // scan 0 was the corrupted one
  EXPECT_EQ(driver.stats().checksum_errors, 1u);
  EXPECT_EQ(driver.stats().dropped_scans, 1u);
  EXPECT_EQ(driver.stats().reconnects, 0u);
  EXPECT_EQ(rig.peer.opens(), 1);
  EXPECT_EQ(rig.event_kinds(), std::vector<DriverEventKind>{DriverEventKind::kChecksumError});
}

TEST(UrgDriverTest, SingleScanAfterATimeoutReconnectsAndAsksAgain) {
  Rig rig;
  rig.peer.fail_next("GD", FakeFault::kNoReply);
  UrgDriver& driver = rig.driver();
  driver.connect();
  const Scan scan = driver.single_scan();
  expect_scan_of(scan, 0, 44, 725);  // the lost GD was never executed
  EXPECT_EQ(driver.stats().timeouts, 1u);
  EXPECT_EQ(driver.stats().reconnects, 1u);
  EXPECT_EQ(rig.peer.opens(), 2);
  EXPECT_EQ(rig.event_kinds(), (std::vector<DriverEventKind>{DriverEventKind::kTimeout,
                                                             DriverEventKind::kReconnected}));
}

TEST(UrgDriverTest, GarbageInsteadOfAScanIsReportedAndRiddenOut) {
  Rig rig;
  rig.peer.fail_next("GD", FakeFault::kGarbage);
  UrgDriver& driver = rig.driver();
  driver.connect();
  const Scan scan = driver.single_scan();
  expect_scan_of(scan, 1, 44, 725);
  EXPECT_EQ(driver.stats().malformed_frames, 1u);
  EXPECT_EQ(driver.stats().timeouts, 1u);  // the echo it waited for never came
  EXPECT_EQ(driver.stats().reconnects, 1u);
}

TEST(UrgDriverTest, SingleScanAfterAHangUpReopensThePort) {
  Rig rig;
  rig.peer.fail_next("GD", FakeFault::kHangUp);
  UrgDriver& driver = rig.driver();
  driver.connect();
  const Scan scan = driver.single_scan();
  expect_scan_of(scan, 0, 44, 725);
  EXPECT_EQ(driver.stats().disconnects, 1u);
  EXPECT_EQ(driver.stats().reconnects, 1u);
  EXPECT_EQ(rig.peer.opens(), 2);
}

TEST(UrgDriverTest, SingleScanGivesUpWhenTheDeviceNeverComesBack) {
  Rig rig;
  rig.peer.fail_next("GD", FakeFault::kHangUp);
  UrgDriver& driver = rig.driver();
  driver.connect();
  rig.peer.fail_opens(100);
  const std::string error = error_of([&] { driver.single_scan(); });
  EXPECT_TRUE(contains(error, "gave up after 3 reconnect attempts")) << error;
  EXPECT_TRUE(contains(error, FakeUrgPeer::kOpenError)) << error;
  EXPECT_EQ(rig.peer.open_attempts(), 1 + 3);
}

TEST(UrgDriverTest, ScanThatTheDeviceRefusesIsAnErrorNotARetry) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  scip::ScanRequest r;
  r.end_step = 900;  // beyond the URG-04LX's step 768: status 04
  const std::string error = error_of([&] { driver.single_scan(r); });
  EXPECT_TRUE(contains(error, "refused: status 04")) << error;
  EXPECT_EQ(rig.peer.scans_sent(), 0u);
  EXPECT_EQ(driver.stats().dropped_scans, 0u);
}

TEST(UrgDriverTest, BrokenLaserIsAnError) {
  Rig rig;
  rig.peer.set_laser_broken(true);
  UrgDriver& driver = rig.driver();
  const std::string error = error_of([&] { driver.single_scan(); });
  EXPECT_TRUE(contains(error, "laser cannot be switched on")) << error;
  EXPECT_TRUE(contains(error, "01")) << error;
}

TEST(UrgDriverTest, InvalidScanRequestIsRefusedBeforeAnyTraffic) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  scip::ScanRequest r;
  r.start_step = 500;
  r.end_step = 400;
  // Options are checked at the entry point (docs/errors.md), before anything is sent.
  EXPECT_THROW(driver.single_scan(r), InvalidOptions);
  EXPECT_THROW(driver.stream(r, 1, [](const Scan&) { return true; }), InvalidOptions);
  EXPECT_TRUE(rig.peer.commands().empty());
}

// ---- Streams ------------------------------------------------------------------------------

TEST(UrgDriverTest, StreamAsksMdForTheCountAndDeliversEveryScanInOrder) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  std::vector<Scan> scans;
  const std::size_t n = driver.stream({}, 5, [&](const Scan& s) {
    scans.push_back(s);
    return true;
  });
  EXPECT_EQ(n, 5u);
  ASSERT_EQ(scans.size(), 5u);
  for (std::size_t k = 0; k < scans.size(); ++k) expect_scan_of(scans[k], k, 44, 725);
  const std::vector<std::string>& c = rig.peer.commands();
  EXPECT_EQ(c[c.size() - 2], "MD0044072501005");
  EXPECT_EQ(c.back(), "QT");  // the stream is closed behind it
  EXPECT_FALSE(rig.peer.streaming());
  EXPECT_EQ(driver.stats().scans, 5u);
}

TEST(UrgDriverTest, StreamSkipsScansByTheRequestedInterval) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  scip::ScanRequest r;
  r.start_step = 380;
  r.end_step = 390;
  r.interval = 2;  // every third scan of the mirror is sent
  std::vector<Scan> scans;
  driver.stream(r, 3, [&](const Scan& s) {
    scans.push_back(s);
    return true;
  });
  ASSERT_EQ(scans.size(), 3u);
  for (std::size_t k = 0; k < scans.size(); ++k) expect_scan_of(scans[k], 3 * k, 380, 390);
  EXPECT_EQ(rig.peer.commands()[4], "MD0380039001203");
}

TEST(UrgDriverTest, UnlimitedStreamStopsWhenTheHandlerSaysSo) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  int seen = 0;
  const std::size_t n = driver.stream({}, 0, [&](const Scan&) { return ++seen < 3; });
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(rig.peer.commands()[4], "MD0044072501000");
  EXPECT_EQ(rig.peer.commands().back(), "QT");
  EXPECT_FALSE(rig.peer.streaming());
}

TEST(UrgDriverTest, StreamOfMoreThan99ScansAsksForAnUnlimitedOne) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  scip::ScanRequest r;
  r.start_step = 384;
  r.end_step = 388;
  std::uint64_t last_time = 0;
  const std::size_t n = driver.stream(r, 120, [&](const Scan& s) {
    last_time = s.device_time_ms;
    return true;
  });
  EXPECT_EQ(n, 120u);
  EXPECT_EQ(last_time, 119 * kScanPeriodMs);
  EXPECT_EQ(rig.peer.commands()[4], "MD0384038801000");
  EXPECT_FALSE(rig.peer.streaming());
}

TEST(UrgDriverTest, ChecksumErrorInAStreamDropsThatScanAndAsksForTheMissingOne) {
  Rig rig;
  rig.peer.fail_scan(2, FakeFault::kBadChecksum);
  UrgDriver& driver = rig.driver();
  std::vector<std::uint32_t> times;
  const std::size_t n = driver.stream({}, 5, [&](const Scan& s) {
    times.push_back(s.device_time_ms);
    return true;
  });
  EXPECT_EQ(n, 5u);
  // Scan 2 is dropped, never half delivered; the MD of 5 ends after scan 4 and one more is
  // asked for.
  EXPECT_EQ(times, (std::vector<std::uint32_t>{0, 100, 300, 400, 500}));
  EXPECT_EQ(driver.stats().checksum_errors, 1u);
  EXPECT_EQ(driver.stats().dropped_scans, 1u);
  EXPECT_EQ(driver.stats().reconnects, 0u);
  const std::vector<std::string>& c = rig.peer.commands();
  EXPECT_NE(std::find(c.begin(), c.end(), "MD0044072501005"), c.end());
  EXPECT_NE(std::find(c.begin(), c.end(), "MD0044072501001"), c.end());
}

TEST(UrgDriverTest, DamagedLastFrameOfACountedStreamAsksForTheRestOnTheSamePort) {
  Rig rig;
  rig.peer.fail_scan(4, FakeFault::kBadChecksum);  // the last of the MD of 5
  UrgDriver& driver = rig.driver();
  std::vector<std::uint32_t> times;
  const std::size_t n = driver.stream({}, 5, [&](const Scan& s) {
    times.push_back(s.device_time_ms);
    return true;
  });
  EXPECT_EQ(n, 5u);
  EXPECT_EQ(times, (std::vector<std::uint32_t>{0, 100, 200, 300, 500}));
  // No wait for a frame that never comes, no reconnect: one more scan asked for at once.
  EXPECT_EQ(driver.stats().timeouts, 0u);
  EXPECT_EQ(driver.stats().reconnects, 0u);
  EXPECT_EQ(rig.peer.opens(), 1);
  const std::vector<std::string>& c = rig.peer.commands();
  EXPECT_NE(std::find(c.begin(), c.end(), "MD0044072501001"), c.end());
}

TEST(UrgDriverTest, GarbageInAStreamIsDroppedAndTheStreamGoesOn) {
  Rig rig;
  rig.peer.fail_scan(1, FakeFault::kGarbage);
  UrgDriver& driver = rig.driver();
  std::vector<std::uint32_t> times;
  driver.stream({}, 0, [&](const Scan& s) {
    times.push_back(s.device_time_ms);
    return times.size() < 3;
  });
  EXPECT_EQ(times, (std::vector<std::uint32_t>{0, 200, 300}));
  EXPECT_EQ(driver.stats().malformed_frames, 1u);
  EXPECT_EQ(driver.stats().dropped_scans, 1u);
  EXPECT_EQ(rig.peer.opens(), 1);
}

TEST(UrgDriverTest, StalledStreamTimesOutReconnectsAndResumes) {
  Rig rig;
  rig.peer.fail_scan(2, FakeFault::kNoReply);
  UrgDriver& driver = rig.driver();
  std::vector<Scan> scans;
  const std::size_t n = driver.stream({}, 5, [&](const Scan& s) {
    scans.push_back(s);
    return true;
  });
  EXPECT_EQ(n, 5u);
  EXPECT_EQ(driver.stats().timeouts, 1u);
  EXPECT_EQ(driver.stats().reconnects, 1u);
  EXPECT_EQ(rig.peer.opens(), 2);
  // After the reconnect the 3 scans still missing are asked for.
  const std::vector<std::string>& c = rig.peer.commands();
  EXPECT_NE(std::find(c.begin(), c.end(), "MD0044072501003"), c.end());
  ASSERT_EQ(scans.size(), 5u);
  expect_scan_of(scans[1], 1, 44, 725);
  expect_scan_of(scans[2], 3, 44, 725);
}

TEST(UrgDriverTest, HangUpInAStreamReconnectsThroughFailedOpens) {
  Rig rig;
  rig.peer.fail_scan(1, FakeFault::kHangUp);
  UrgDriver& driver = rig.driver();
  driver.connect();
  rig.peer.fail_opens(2);  // the device is away for two attempts
  std::size_t n = driver.stream({}, 4, [](const Scan&) { return true; });
  EXPECT_EQ(n, 4u);
  EXPECT_EQ(driver.stats().disconnects, 1u);
  EXPECT_EQ(driver.stats().reconnects, 1u);
  EXPECT_EQ(rig.peer.open_attempts(), 1 + 3);
  EXPECT_EQ(rig.event_kinds(), (std::vector<DriverEventKind>{DriverEventKind::kDisconnected,
                                                             DriverEventKind::kReconnected}));
}

TEST(UrgDriverTest, StreamEndsWithAnErrorWhenTheDeviceIsGoneForGood) {
  Rig rig;
  rig.peer.fail_scan(1, FakeFault::kHangUp);
  UrgDriver& driver = rig.driver();
  driver.connect();
  rig.peer.fail_opens(100);
  std::size_t delivered = 0;
  const std::string error = error_of([&] {
    driver.stream({}, 4, [&](const Scan&) {
      ++delivered;
      return true;
    });
  });
  EXPECT_TRUE(contains(error, "gave up after 3 reconnect attempts")) << error;
  EXPECT_EQ(delivered, 1u);
  EXPECT_FALSE(driver.connected());
}

TEST(UrgDriverTest, ReconnectBacksOffDoublingUpToTheMaximum) {
  Rig rig;
  rig.peer.fail_next("GD", FakeFault::kHangUp);
  UrgDriverOptions o = fast_options();
  o.reconnect_initial_s = 0.005;
  o.reconnect_max_s = 0.02;
  o.max_reconnect_attempts = 5;
  UrgDriver& driver = rig.driver(o);
  driver.connect();
  rig.peer.fail_opens(3);
  const auto start = std::chrono::steady_clock::now();
  driver.single_scan();
  const auto waited = std::chrono::steady_clock::now() - start;
  // Back-offs before the four attempts: 5, 10, 20 and (capped) 20 ms.
  EXPECT_GE(waited, std::chrono::milliseconds(55));
  EXPECT_EQ(rig.peer.open_attempts(), 1 + 4);
}

// ---- Laser, reset, close ------------------------------------------------------------------

TEST(UrgDriverTest, LaserOnResetStopAndCloseSendTheirCommands) {
  Rig rig;
  UrgDriver& driver = rig.driver();
  driver.laser_on();
  EXPECT_TRUE(rig.peer.laser_on());
  driver.laser_on();  // already on: status 02 is fine
  driver.reset();
  EXPECT_FALSE(rig.peer.laser_on());
  EXPECT_EQ(rig.peer.commands().back(), "RS");
  driver.laser_on();
  driver.stop();
  EXPECT_FALSE(rig.peer.laser_on());
  EXPECT_EQ(rig.peer.commands().back(), "QT");
  driver.laser_on();
  driver.close();
  EXPECT_FALSE(driver.connected());
  EXPECT_EQ(rig.peer.commands().back(), "QT");
  EXPECT_FALSE(rig.peer.laser_on());
  const std::size_t sent = rig.peer.commands().size();
  driver.close();  // closing twice sends nothing
  EXPECT_EQ(rig.peer.commands().size(), sent);
}

TEST(UrgDriverTest, DestructorSwitchesTheLaserOff) {
  Rig rig;
  rig.driver().laser_on();
  ASSERT_TRUE(rig.peer.laser_on());
  rig.driver_.reset();
  EXPECT_EQ(rig.peer.commands().back(), "QT");
  EXPECT_FALSE(rig.peer.laser_on());
}

}  // namespace
}  // namespace osr::lrf
