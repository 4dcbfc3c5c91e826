// Every public entry point of `lrf` that takes options: bad options or a bad scan request are
// an osr::InvalidOptions naming the function, inputs of disagreeing sizes an
// osr::ContractViolation (docs/errors.md). No device is needed: the checks come first.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/lrf/scip_codec.hpp"
#include "osr/lrf/serial_port.hpp"
#include "osr/lrf/tilt_assembly.hpp"
#include "osr/lrf/urg_driver.hpp"

namespace osr::lrf {
namespace {

// An opener that must never be called: the options are checked before any device is opened.
UrgDriver::Opener no_device() {
  return [](std::string* error) -> std::unique_ptr<SerialTransport> {
    ADD_FAILURE() << "the driver opened a device";
    if (error) *error = "no device";
    return nullptr;
  };
}

scip::ScanRequest bad_request() {
  scip::ScanRequest r;
  r.end_step = r.start_step - 1;
  return r;
}

TEST(LrfBadOptionsTest, DriverWithBadOptionsIsInvalidOptions) {
  UrgDriverOptions o;
  o.reply_timeout_s = 0;
  EXPECT_THROW(UrgDriver(o, no_device()), InvalidOptions);
  o = {};
  o.device.clear();
  EXPECT_THROW(UrgDriver(o, no_device()), InvalidOptions);
  o = {};
  o.baud = 12345;
  EXPECT_THROW(UrgDriver{o}, InvalidOptions);
  o = {};
  o.max_reconnect_attempts = 0;
  EXPECT_THROW(UrgDriver(o, no_device()), InvalidOptions);
}

TEST(LrfBadOptionsTest, DriverWithABadScanRequestIsInvalidOptionsBeforeAnyDevice) {
  UrgDriver driver(UrgDriverOptions{}, no_device());
  EXPECT_THROW(driver.single_scan(bad_request()), InvalidOptions);
  EXPECT_THROW(driver.stream(bad_request(), 1, [](const Scan&) { return true; }), InvalidOptions);
  scip::ScanRequest r;
  r.tag = "no;semicolons";
  EXPECT_THROW(driver.single_scan(r), InvalidOptions);
}

TEST(LrfBadOptionsTest, DeviceErrorIsAnOsrError) {
  // The tools catch osr::Error; the driver's errors are among them.
  const DeviceError e("gone");
  const osr::Error& as_osr = e;
  EXPECT_STREQ(as_osr.what(), "gone");
  static_assert(std::is_same_v<DriverError, DeviceError>);
}

TEST(LrfBadOptionsTest, CommandsOfABadRequestAreInvalidOptions) {
  const std::string why = [] {
    try {
      scip::md_command(bad_request());
    } catch (const InvalidOptions& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_EQ(why.rfind("md_command: ", 0), 0u) << why;
  EXPECT_THROW(scip::gd_command(bad_request()), InvalidOptions);
  scip::ScanRequest r;
  r.cluster = 100;
  EXPECT_THROW(scip::gd_command(r), InvalidOptions);
  const scip::Frame frame;
  EXPECT_THROW(scip::decode_scan_frame(frame, bad_request(), false, UrgParameters{}),
               InvalidOptions);
  UrgParameters bad_urg;
  bad_urg.angular_resolution = 0;
  EXPECT_THROW(scip::decode_scan_frame(frame, scip::ScanRequest{}, false, bad_urg), InvalidOptions);
}

TEST(LrfBadOptionsTest, SerialPortWithABadBaudIsInvalidOptions) {
  std::string error;
  EXPECT_THROW(SerialPort::open("/dev/null", SerialPortOptions{12345}, &error), InvalidOptions);
}

TEST(LrfBadOptionsTest, TiltAssemblyWithMismatchedInputsIsAContractViolation) {
  const geometry::HeadKinematics head;
  const UrgParameters urg;
  Scan scan;
  scan.ranges_mm.assign(static_cast<std::size_t>(scan.last_step - scan.first_step + 1), 1000);
  const std::vector<Scan> scans = {scan, scan};
  const std::vector<ScanPose> one_pose = {ScanPose::fixed(0, 0, 0)};
  EXPECT_THROW(assemble_tilt_scan(scans, one_pose, head, urg), ContractViolation);
  std::vector<ScanPose> poses = {ScanPose::fixed(0, 0, 0), ScanPose::fixed(0, 0.1, 0)};
  poses[1].tilt_per_value = {0.1, 0.2};  // not one β per value
  EXPECT_THROW(assemble_tilt_scan(scans, poses, head, urg), ContractViolation);
  poses[1].tilt_per_value.clear();
  EXPECT_NO_THROW(assemble_tilt_scan(scans, poses, head, urg));
}

TEST(LrfBadOptionsTest, TiltAssemblyWithBadKinematicsOrUrgIsInvalidOptions) {
  geometry::HeadKinematics head;
  head.tilt.gear_ratio = 0;
  UrgParameters urg;
  Scan scan;
  scan.ranges_mm.assign(static_cast<std::size_t>(scan.last_step - scan.first_step + 1), 1000);
  const std::vector<Scan> scans = {scan};
  const std::vector<ScanPose> poses = {ScanPose::fixed(0, 0, 0)};
  EXPECT_THROW(assemble_tilt_scan(scans, poses, head, urg), InvalidOptions);
  RawTiltScan raw;
  EXPECT_THROW(assemble_tilt_scan(raw, head, urg), InvalidOptions);
  head = {};
  urg.min_range_mm = 0;
  EXPECT_THROW(assemble_tilt_scan(scans, poses, head, urg), InvalidOptions);
  EXPECT_THROW(assemble_tilt_scan(raw, head, urg), InvalidOptions);
  EXPECT_THROW(TiltAssembler(head, urg).grid(), InvalidOptions);
}

}  // namespace
}  // namespace osr::lrf
