#include "osr/lrf/urg_driver.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace osr::lrf {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

milliseconds ms_of(double seconds) {
  return milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

}  // namespace

const char* to_string(DriverEventKind kind) {
  switch (kind) {
    case DriverEventKind::kTimeout:
      return "timeout";
    case DriverEventKind::kChecksumError:
      return "checksum error";
    case DriverEventKind::kMalformedFrame:
      return "malformed frame";
    case DriverEventKind::kErrorStatus:
      return "error status";
    case DriverEventKind::kDisconnected:
      return "disconnected";
    case DriverEventKind::kReconnected:
      return "reconnected";
  }
  return "?";
}

std::string UrgDriverOptions::validate() const {
  if (device.empty()) return "device path is empty";
  if (const std::string why = SerialPortOptions{baud}.validate(); !why.empty()) return why;
  if (!(reply_timeout_s > 0)) return "reply_timeout_s must be > 0";
  if (!(scan_timeout_s > 0)) return "scan_timeout_s must be > 0";
  if (!(reconnect_initial_s >= 0) || !(reconnect_max_s >= reconnect_initial_s))
    return "need 0 <= reconnect_initial_s <= reconnect_max_s";
  if (max_reconnect_attempts < 1) return "max_reconnect_attempts must be >= 1";
  return {};
}

UrgDriver::UrgDriver(UrgDriverOptions options)
    : UrgDriver(options, [device = options.device, baud = options.baud](std::string* error) {
        return std::unique_ptr<SerialTransport>(
            SerialPort::open(device, SerialPortOptions{baud}, error));
      }) {}

UrgDriver::UrgDriver(UrgDriverOptions options, Opener opener)
    : options_(std::move(options)), opener_(std::move(opener)) {
  require_valid(options_, "UrgDriver");
}

UrgDriver::~UrgDriver() { close(); }

milliseconds UrgDriver::reply_timeout() const { return ms_of(options_.reply_timeout_s); }

void UrgDriver::emit(DriverEventKind kind, const std::string& detail) {
  switch (kind) {
    case DriverEventKind::kTimeout:
      ++stats_.timeouts;
      break;
    case DriverEventKind::kChecksumError:
      ++stats_.checksum_errors;
      break;
    case DriverEventKind::kMalformedFrame:
      ++stats_.malformed_frames;
      break;
    case DriverEventKind::kErrorStatus:
      ++stats_.error_statuses;
      break;
    case DriverEventKind::kDisconnected:
      ++stats_.disconnects;
      break;
    case DriverEventKind::kReconnected:
      ++stats_.reconnects;
      break;
  }
  if (on_event_) on_event_({kind, detail});
}

void UrgDriver::drop_port() {
  port_.reset();
  parser_ = scip::FrameParser{};
  streaming_ = false;
}

UrgDriver::Fault UrgDriver::send(const std::string& line) {
  const IoStatus s = port_->write(line + "\n", reply_timeout());
  if (s == IoStatus::kClosed) return Fault::kLost;
  if (s == IoStatus::kTimeout) return Fault::kTimedOut;
  return Fault::kNone;
}

UrgDriver::Reply UrgDriver::read_frame(milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  char buffer[4096];
  for (;;) {
    while (std::optional<scip::FrameParser::Event> e = parser_.next()) {
      if (e->is_frame) return {std::move(e->frame)};
      if (streaming_) ++stats_.dropped_scans;
      emit(DriverEventKind::kMalformedFrame,
           std::string(scip::to_string(e->error)) + ": " + e->detail);
    }
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      parser_.reset();  // a partial frame is dropped, not completed later
      if (std::optional<scip::FrameParser::Event> e = parser_.next(); e && streaming_)
        ++stats_.dropped_scans;
      return {{}, Fault::kTimedOut};
    }
    std::size_t got = 0;
    const IoStatus s = port_->read(buffer, sizeof buffer, left, &got);
    if (s == IoStatus::kClosed) return {{}, Fault::kLost};
    if (s == IoStatus::kOk) parser_.feed(std::string_view(buffer, got));
  }
}

UrgDriver::Reply UrgDriver::transact(const std::string& command, milliseconds timeout) {
  if (const Fault f = send(command); f != Fault::kNone) return {{}, f};
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) return {{}, Fault::kTimedOut};
    Reply r = read_frame(left);
    if (!r.ok() || r.frame.echo == command) return r;
    // Anything else is a leftover of an earlier command (e.g. MD frames still in flight).
  }
}

scip::Frame UrgDriver::transact_or_throw(const std::string& command) {
  Reply r = transact(command, reply_timeout());
  if (r.fault == Fault::kLost) {
    drop_port();
    throw DeviceError(options_.device + ": device vanished");
  }
  if (r.fault == Fault::kTimedOut) throw DeviceError(options_.device + ": no reply to " + command);
  return std::move(r.frame);
}

std::string UrgDriver::handshake() {
  const auto what = [](Fault f) {
    return f == Fault::kLost ? "device vanished while connecting" : "no reply (timeout)";
  };
  // QT stops a stream left running and tells SCIP 2.0 from 1.1 (SCIP2.md §1): no reply in
  // time is a device in SCIP 1.1.
  const Reply probe = transact("QT", reply_timeout());
  if (probe.fault == Fault::kLost) return what(probe.fault);
  if (!probe.ok() || probe.frame.status_line != "00P") {
    // Its status is ignored: 0E when the device already speaks 2.0.
    const Reply to_scip2 = transact("SCIP2.0", reply_timeout());
    if (!to_scip2.ok()) return what(to_scip2.fault);
    const Reply qt = transact("QT", reply_timeout());
    if (!qt.ok()) return what(qt.fault);
    if (qt.frame.status_line != "00P") return "QT refused after SCIP2.0";
  }
  DeviceInfo info;
  for (const auto& [command, values] :
       {std::pair{"VV", &info.version}, {"PP", &info.pp}, {"II", &info.status}}) {
    const Reply r = transact(command, reply_timeout());
    if (!r.ok()) return what(r.fault);
    const scip::KeyValueResult kv = scip::decode_key_values(r.frame);
    if (!kv.ok())
      return std::string(command) + " reply: " + scip::to_string(kv.error) + " (" + kv.detail + ")";
    *values = kv.values;
    std::string why;
    if (values == &info.pp &&
        scip::parameters_from_pp(info.pp, info.parameters, &why) != scip::DecodeError::kNone)
      return why;
  }
  info_ = std::move(info);
  return {};
}

std::string UrgDriver::connect_once() {
  drop_port();
  std::string error;
  std::unique_ptr<SerialTransport> port = opener_(&error);
  if (!port) return error.empty() ? options_.device + ": cannot open" : error;
  port_ = std::move(port);
  port_->discard_input();
  if (const std::string why = handshake(); !why.empty()) {
    drop_port();
    return options_.device + ": " + why;
  }
  return {};
}

void UrgDriver::connect() {
  stop_requested_ = false;
  if (const std::string why = connect_once(); !why.empty()) throw DeviceError(why);
}

UrgDriver::Reconnect UrgDriver::reconnect(const std::string& why, std::string* why_not) {
  double backoff = options_.reconnect_initial_s;
  std::string last = why;
  for (int attempt = 1; attempt <= options_.max_reconnect_attempts; ++attempt) {
    const Clock::time_point until = Clock::now() + ms_of(backoff);
    while (Clock::now() < until) {
      if (stop_requested_) {
        *why_not = "stopped while reconnecting";
        return Reconnect::kStopped;
      }
      std::this_thread::sleep_for(milliseconds(5));
    }
    last = connect_once();
    if (last.empty()) {
      emit(DriverEventKind::kReconnected,
           "after " + why + " (attempt " + std::to_string(attempt) + ")");
      return Reconnect::kConnected;
    }
    backoff = std::min(std::max(backoff * 2, 0.01), options_.reconnect_max_s);
  }
  *why_not = "gave up after " + std::to_string(options_.max_reconnect_attempts) +
             " reconnect attempts: " + last;
  return Reconnect::kGaveUp;
}

void UrgDriver::count_decode_failure(const scip::ScanDecodeResult& d) {
  ++stats_.dropped_scans;
  if (d.error == scip::DecodeError::kBadChecksum)
    emit(DriverEventKind::kChecksumError, d.detail);
  else if (d.error == scip::DecodeError::kBadStatus)
    emit(DriverEventKind::kErrorStatus, d.detail);
  else
    emit(DriverEventKind::kMalformedFrame, std::string(scip::to_string(d.error)) + ": " + d.detail);
}

void UrgDriver::laser_on() {
  if (!port_) connect();
  const scip::Frame f = transact_or_throw("BM");
  if (f.status_line != "00P" && f.status_line != "02R")
    throw DeviceError("BM: laser cannot be switched on (status '" + f.status_line + "')");
}

Scan UrgDriver::single_scan(scip::ScanRequest request) {
  require_valid(request, "UrgDriver::single_scan");
  stop_requested_ = false;
  std::string last = "no attempt";
  // A lost port or a timeout: reported, the port dropped, and the next attempt reconnects.
  const auto ride_out = [&](Fault fault) {
    if (fault == Fault::kLost) {
      emit(DriverEventKind::kDisconnected, options_.device);
      last = "disconnect";
    } else {
      emit(DriverEventKind::kTimeout, "GD reply");
      last = "timeout";
    }
    drop_port();
  };
  for (int attempt = 0; attempt < options_.max_reconnect_attempts; ++attempt) {
    if (!port_) {
      std::string why_not;
      if (reconnect(last, &why_not) != Reconnect::kConnected) throw DeviceError(why_not);
    }
    const Reply bm = transact("BM", reply_timeout());
    if (!bm.ok()) {
      ride_out(bm.fault);
      continue;
    }
    if (bm.frame.status_line != "00P" && bm.frame.status_line != "02R")
      throw DeviceError("BM: laser cannot be switched on (status '" + bm.frame.status_line + "')");
    const std::string command = scip::gd_command(request);
    const Reply gd = transact(command, reply_timeout());
    if (!gd.ok()) {
      ride_out(gd.fault);
      continue;
    }
    const scip::Frame& f = gd.frame;
    scip::ScanDecodeResult d = scip::decode_scan_frame(f, request, false, info_.parameters);
    if (d.ok()) {
      d.scan.host_time = std::chrono::system_clock::now();
      ++stats_.scans;
      return d.scan;
    }
    if (d.error == scip::DecodeError::kBadStatus && f.status() >= "01" && f.status() <= "07")
      throw DeviceError(command + " refused: status " + f.status());
    count_decode_failure(d);
    last = d.detail;
  }
  throw DeviceError("no whole scan after " + std::to_string(options_.max_reconnect_attempts) +
                    " attempts: " + last);
}

// One stream() call: the request, the scans wanted and delivered, with a stage per step of its
// loop: a port, an MD/MS started, its frames taken, a fault ridden out.
struct UrgDriver::Streaming {
  // How starting an MD/MS went.
  enum class Start {
    kStarted,  // 00P: its frames follow
    kRetry,    // a fault (ridden out) or a mangled reply: try again
    kStopped,  // refused after request_stop(): give up quietly
  };
  static constexpr std::size_t kCountDigits = 13;  // M?ssss eeee cc i: the count follows

  UrgDriver& driver;
  scip::ScanRequest& request;  // its `scans` set for each MD/MS sent
  const std::size_t count;     // scans wanted (0 = no limit)
  const ScanHandler& on_scan;
  const milliseconds frame_timeout;  // longest wait for the next frame of a stream
  std::size_t delivered = 0;         // scans handed to on_scan

  // Stop asked for, or all scans wanted delivered.
  bool done() const { return driver.stop_requested_ || (count != 0 && delivered >= count); }

  // A lost port or a timeout: reported, the port dropped, and the loop reconnects.
  void ride_out(Fault fault) const {
    if (fault == Fault::kLost)
      driver.emit(DriverEventKind::kDisconnected, driver.options_.device + " while streaming");
    else
      driver.emit(DriverEventKind::kTimeout,
                  "no scan within " + std::to_string(frame_timeout.count()) + " ms");
    driver.drop_port();
  }

  // An open port, reconnecting when there is none: false when stopped during a reconnect;
  // DeviceError when the reconnect attempts ran out.
  bool have_port() const {
    if (driver.port_) return true;
    std::string why_not;
    if (driver.reconnect("a fault", &why_not) == Reconnect::kConnected) return true;
    if (driver.stop_requested_) return false;  // stopped during a reconnect
    throw DeviceError(why_not);
  }

  // The MD/MS command for the scans still wanted (request.scans set: 0 = unlimited when more
  // than 99 are left).
  std::string next_command() const {
    const std::size_t left = count == 0 ? 0 : count - delivered;
    request.scans = left > 99 ? 0 : static_cast<int>(left);
    return scip::md_command(request);
  }

  // Sends `command` and reads its first reply; a refusal (a valid status other than 00) is a
  // DeviceError unless stop was asked for.
  Start start(const std::string& command) const {
    const Reply first = driver.transact(command, driver.reply_timeout());
    if (!first.ok()) {
      ride_out(first.fault);
      return Start::kRetry;
    }
    if (first.frame.status_line == "00P") return Start::kStarted;
    if (first.frame.status_ok()) {
      if (driver.stop_requested_) return Start::kStopped;
      throw DeviceError(command + " refused: status " + first.frame.status());
    }
    driver.emit(DriverEventKind::kMalformedFrame,
                "MD reply status '" + first.frame.status_line + "'");
    return Start::kRetry;
  }

  // Takes the frames of the running `command`, decoding each and handing it to on_scan, until
  // done(), this MD's last scan, or a fault (returned; kNone otherwise). Bad frames are
  // counted and skipped.
  Fault take_frames(const std::string& command) {
    // A counted MD sends request.scans frames: once they all came, whole or damaged, it is
    // over, even when the damaged one was the last (its count of scans left unreadable).
    int frames_seen = 0;
    const auto md_over = [&] { return request.scans != 0 && frames_seen >= request.scans; };
    for (;;) {
      const Reply r = driver.read_frame(frame_timeout);
      if (!r.ok()) return r.fault;
      ++frames_seen;
      const scip::Frame& f = r.frame;
      if (f.echo.size() != command.size() ||
          f.echo.compare(0, kCountDigits, command, 0, kCountDigits) != 0) {
        // Once the stream runs only its frames come: this is one mangled in its echo.
        ++driver.stats_.dropped_scans;
        driver.emit(DriverEventKind::kMalformedFrame, "echo '" + f.echo + "'");
        if (md_over()) return Fault::kNone;  // ask for the remainder on the same port
        continue;
      }
      int remaining = -1;
      scip::ScanDecodeResult d =
          scip::decode_scan_frame(f, request, true, driver.info_.parameters, &remaining);
      if (!d.ok()) {
        driver.count_decode_failure(d);
        if (md_over()) return Fault::kNone;  // ask for the remainder on the same port
        continue;
      }
      d.scan.host_time = std::chrono::system_clock::now();
      ++driver.stats_.scans;
      ++delivered;
      if (!on_scan(d.scan)) driver.stop_requested_ = true;
      if (done()) return Fault::kNone;
      if (request.scans != 0 && remaining == 0) return Fault::kNone;  // this MD is over: ask again
    }
  }
};

std::size_t UrgDriver::stream(scip::ScanRequest request, std::size_t count,
                              const ScanHandler& on_scan) {
  request.scans = 0;
  require_valid(request, "UrgDriver::stream");
  stop_requested_ = false;
  if (!port_) connect();
  Streaming s{
      *this, request, count, on_scan,
      ms_of(info_.parameters.scan_period_s() * (request.interval + 1) + options_.scan_timeout_s)};
  while (!s.done()) {
    if (!s.have_port()) break;
    const std::string command = s.next_command();
    const Streaming::Start start = s.start(command);
    if (start == Streaming::Start::kStopped) break;
    if (start == Streaming::Start::kRetry) continue;
    streaming_ = true;
    if (const Fault fault = s.take_frames(command); fault != Fault::kNone)
      s.ride_out(fault);
    else
      streaming_ = false;
  }
  streaming_ = false;
  if (port_ && !transact("QT", reply_timeout()).ok()) drop_port();
  return s.delivered;
}

void UrgDriver::stop() {
  if (!port_) return;
  const scip::Frame f = transact_or_throw("QT");
  if (f.status_line != "00P") throw DeviceError("QT: status '" + f.status_line + "'");
}

void UrgDriver::reset() {
  if (!port_) connect();
  const scip::Frame f = transact_or_throw("RS");
  if (f.status_line != "00P") throw DeviceError("RS: status '" + f.status_line + "'");
}

void UrgDriver::close() {
  if (!port_) return;
  // close() runs in the destructor: the user's event handler must not make it throw.
  try {
    (void)transact("QT", milliseconds(200));
  } catch (...) {
  }
  drop_port();
}

}  // namespace osr::lrf
