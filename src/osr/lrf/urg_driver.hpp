#pragma once
// The URG-04LX driver over SCIP 2.0 (ALGORITHMS.md §5.2, ../shared/SCIP2.md §10): connect
// (QT probe, SCIP2.0 if needed, VV/PP/II), single GD scans, continuous MD streams to a
// callback, QT, RS. Faults — a read timeout, checksum errors, a malformed stream, the device
// vanishing — are expected: they are values inside the driver, reported as events and
// counted, and the driver then retries or reconnects with back-off and goes on. A scan handed
// out is whole and checked, never half. Only what a caller cannot continue from throws
// (docs/errors.md): DeviceError (the device gone for good, a request it refuses) and
// osr::InvalidOptions (bad options or a bad scan request).

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "osr/core/error.hpp"
#include "osr/core/urg_parameters.hpp"
#include "osr/lrf/scan.hpp"
#include "osr/lrf/scip_codec.hpp"
#include "osr/lrf/serial_port.hpp"

namespace osr::lrf {

struct UrgDriverOptions {
  std::string device = "/dev/ttyACM0";  // serial port path (a CDC-ACM port, or a pty)
  int baud = 115200;                    // bit rate of the port
  double reply_timeout_s = 1.0;         // s, longest wait for a command's reply
  double scan_timeout_s = 1.0;          // s, beyond the scan period, before a stream times out
  double reconnect_initial_s = 0.05;    // s, first back-off after a fault
  double reconnect_max_s = 2.0;         // s, longest back-off (doubles after each failure)
  int max_reconnect_attempts = 30;      // failed attempts in a row before giving up
  std::string validate() const;
};

// What the device says about itself.
struct DeviceInfo {
  std::map<std::string, std::string> version;  // VV: VEND, PROD, FIRM, PROT, SERI
  std::map<std::string, std::string> pp;       // PP as sent
  std::map<std::string, std::string> status;   // II: MODL, LASR, SCSP, MESM, SBPS, TIME, STAT
  UrgParameters parameters;                    // from PP
};

enum class DriverEventKind {
  kTimeout,         // no reply or frame in time
  kChecksumError,   // a frame with a wrong checksum (its scan dropped)
  kMalformedFrame,  // garbage, a truncated or wrong-length frame (its scan dropped)
  kErrorStatus,     // the device answered an error status
  kDisconnected,    // the port vanished or hung up
  kReconnected,     // connected again after a fault
};
const char* to_string(DriverEventKind kind);

struct DriverEvent {
  DriverEventKind kind;
  std::string detail;
};

struct DriverStats {
  std::size_t scans = 0;          // whole scans delivered
  std::size_t dropped_scans = 0;  // scan frames rejected (checksum, length, garbage)
  std::size_t checksum_errors = 0;
  std::size_t malformed_frames = 0;
  std::size_t error_statuses = 0;
  std::size_t timeouts = 0;
  std::size_t disconnects = 0;
  std::size_t reconnects = 0;
};

// A fault the driver could not get past (device gone for good, a request the device refuses,
// no reply to a one-off command).
class DeviceError : public osr::Error {
 public:
  using osr::Error::Error;
};
using DriverError = DeviceError;  // the driver's older name for it

class UrgDriver {
 public:
  // Opens a transport; nullptr + *error when the device is not there.
  using Opener = std::function<std::unique_ptr<SerialTransport>(std::string* error)>;
  using EventHandler = std::function<void(const DriverEvent&)>;
  using ScanHandler = std::function<bool(const Scan&)>;  // false = stop streaming

  // Opens options.device as a SerialPort. Both throw osr::InvalidOptions for bad options.
  explicit UrgDriver(UrgDriverOptions options);
  UrgDriver(UrgDriverOptions options, Opener opener);
  ~UrgDriver();
  UrgDriver(const UrgDriver&) = delete;
  UrgDriver& operator=(const UrgDriver&) = delete;

  void set_event_handler(EventHandler handler) { on_event_ = std::move(handler); }

  // Opens the port and talks SCIP 2.0: QT (and SCIP2.0 if the device speaks 1.1), VV, PP, II.
  // Throws DeviceError when the device is not there or does not answer.
  void connect();
  bool connected() const { return port_ != nullptr; }
  const DeviceInfo& info() const { return info_; }
  const DriverStats& stats() const { return stats_; }

  // One scan: BM, then GD/GS of `request`. Retries through faults (reconnecting); DeviceError
  // when none came after max_reconnect_attempts, osr::InvalidOptions for a bad request.
  Scan single_scan(scip::ScanRequest request = {});
  // Streams MD/MS scans of `request` (its `scans` field is ignored) to `on_scan` until `count`
  // scans were delivered (0 = no limit), on_scan returns false or request_stop() is called;
  // then sends QT. Faults are reported and ridden out. Returns the scans delivered.
  std::size_t stream(scip::ScanRequest request, std::size_t count, const ScanHandler& on_scan);
  // (To hand scans to another thread, push them into a ScanQueue from on_scan.)
  // From any thread: makes stream() return soon (within about reply_timeout_s).
  void request_stop() { stop_requested_ = true; }

  void laser_on();  // BM (status 00 or 02)
  void stop();      // QT: laser off, stops MD/MS
  void reset();     // RS
  void close();     // QT if connected, then closes the port

 private:
  // The expected faults of the port: values, handled where they happen (retry, reconnect).
  enum class Fault {
    kNone,
    kLost,      // the port vanished or hung up
    kTimedOut,  // nothing in time
  };
  // A frame, or the fault that came instead.
  struct Reply {
    scip::Frame frame;
    Fault fault = Fault::kNone;
    bool ok() const { return fault == Fault::kNone; }
  };
  enum class Reconnect { kConnected, kStopped, kGaveUp };
  struct Streaming;  // one stream() call's loop, stage by stage (urg_driver.cpp)

  // Opens the port and runs the handshake; empty when connected, else why not (port dropped).
  std::string connect_once();
  // The SCIP 2.0 handshake on the open port: empty when done, else what went wrong.
  std::string handshake();
  // Reconnects with back-off; *why_not says why when the result is not kConnected.
  Reconnect reconnect(const std::string& why, std::string* why_not);
  void drop_port();
  void emit(DriverEventKind kind, const std::string& detail);
  Fault send(const std::string& line);
  // The next frame within `timeout`; parser errors are reported on the way.
  Reply read_frame(std::chrono::milliseconds timeout);
  // Sends `command` and returns the reply whose echo is `command` (others are skipped).
  Reply transact(const std::string& command, std::chrono::milliseconds timeout);
  // transact() of a one-off command (BM, QT, RS) whose caller cannot go on without its reply:
  // a fault is a DeviceError.
  scip::Frame transact_or_throw(const std::string& command);
  std::chrono::milliseconds reply_timeout() const;
  void count_decode_failure(const scip::ScanDecodeResult& d);

  UrgDriverOptions options_;
  Opener opener_;
  std::unique_ptr<SerialTransport> port_;
  scip::FrameParser parser_;
  DeviceInfo info_;
  DriverStats stats_;
  EventHandler on_event_;
  std::atomic<bool> stop_requested_{false};
  bool streaming_ = false;
};

}  // namespace osr::lrf
