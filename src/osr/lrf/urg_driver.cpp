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
  if (const std::string why = options_.validate(); !why.empty())
    throw DriverError("UrgDriverOptions: " + why);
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

void UrgDriver::send(const std::string& line) {
  const IoStatus s = port_->write(line + "\n", reply_timeout());
  if (s == IoStatus::kClosed) throw Lost{};
  if (s == IoStatus::kTimeout) throw TimedOut{};
}

scip::Frame UrgDriver::read_frame(milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  char buffer[4096];
  for (;;) {
    while (std::optional<scip::FrameParser::Event> e = parser_.next()) {
      if (e->is_frame) return std::move(e->frame);
      if (streaming_) ++stats_.dropped_scans;
      emit(DriverEventKind::kMalformedFrame,
           std::string(scip::to_string(e->error)) + ": " + e->detail);
    }
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      parser_.reset();  // a partial frame is dropped, not completed later
      if (std::optional<scip::FrameParser::Event> e = parser_.next(); e && streaming_)
        ++stats_.dropped_scans;
      throw TimedOut{};
    }
    std::size_t got = 0;
    const IoStatus s = port_->read(buffer, sizeof buffer, left, &got);
    if (s == IoStatus::kClosed) throw Lost{};
    if (s == IoStatus::kOk) parser_.feed(std::string_view(buffer, got));
  }
}

scip::Frame UrgDriver::transact(const std::string& command, milliseconds timeout) {
  send(command);
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) throw TimedOut{};
    scip::Frame f = read_frame(left);
    if (f.echo == command) return f;
    // Anything else is a leftover of an earlier command (e.g. MD frames still in flight).
  }
}

void UrgDriver::connect_once() {
  drop_port();
  std::string error;
  std::unique_ptr<SerialTransport> port = opener_(&error);
  if (!port) throw DriverError(error.empty() ? options_.device + ": cannot open" : error);
  port_ = std::move(port);
  port_->discard_input();
  auto fail = [this](const std::string& what) {
    drop_port();
    throw DriverError(options_.device + ": " + what);
  };
  try {
    // QT stops a stream left running and tells SCIP 2.0 from 1.1 (SCIP2.md §1).
    bool scip2 = false;
    try {
      scip2 = transact("QT", reply_timeout()).status_line == "00P";
    } catch (const TimedOut&) {
    }
    if (!scip2) {
      transact("SCIP2.0", reply_timeout());  // status ignored: 0E when already in 2.0
      if (transact("QT", reply_timeout()).status_line != "00P") fail("QT refused after SCIP2.0");
    }
    DeviceInfo info;
    auto key_values = [&](const char* command) {
      const scip::KeyValueResult kv = scip::decode_key_values(transact(command, reply_timeout()));
      if (!kv.ok())
        fail(std::string(command) + " reply: " + scip::to_string(kv.error) + " (" + kv.detail +
             ")");
      return kv.values;
    };
    info.version = key_values("VV");
    info.pp = key_values("PP");
    std::string why;
    if (scip::parameters_from_pp(info.pp, info.parameters, &why) != scip::DecodeError::kNone)
      fail(why);
    info.status = key_values("II");
    info_ = std::move(info);
  } catch (const Lost&) {
    fail("device vanished while connecting");
  } catch (const TimedOut&) {
    fail("no reply (timeout)");
  }
}

void UrgDriver::connect() {
  stop_requested_ = false;
  connect_once();
}

void UrgDriver::reconnect(const std::string& why) {
  double backoff = options_.reconnect_initial_s;
  std::string last = why;
  for (int attempt = 1; attempt <= options_.max_reconnect_attempts; ++attempt) {
    const Clock::time_point until = Clock::now() + ms_of(backoff);
    while (Clock::now() < until) {
      if (stop_requested_) throw DriverError("stopped while reconnecting");
      std::this_thread::sleep_for(milliseconds(5));
    }
    try {
      connect_once();
      emit(DriverEventKind::kReconnected,
           "after " + why + " (attempt " + std::to_string(attempt) + ")");
      return;
    } catch (const DriverError& e) {
      last = e.what();
    }
    backoff = std::min(std::max(backoff * 2, 0.01), options_.reconnect_max_s);
  }
  throw DriverError("gave up after " + std::to_string(options_.max_reconnect_attempts) +
                    " reconnect attempts: " + last);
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
  try {
    const scip::Frame f = transact("BM", reply_timeout());
    if (f.status_line != "00P" && f.status_line != "02R")
      throw DriverError("BM: laser cannot be switched on (status '" + f.status_line + "')");
  } catch (const Lost&) {
    drop_port();
    throw DriverError(options_.device + ": device vanished");
  } catch (const TimedOut&) {
    throw DriverError(options_.device + ": no reply to BM");
  }
}

Scan UrgDriver::single_scan(scip::ScanRequest request) {
  if (const std::string why = request.validate(); !why.empty())
    throw DriverError("scan request: " + why);
  stop_requested_ = false;
  std::string last = "no attempt";
  for (int attempt = 0; attempt < options_.max_reconnect_attempts; ++attempt) {
    try {
      if (!port_) reconnect(last);
      const scip::Frame bm = transact("BM", reply_timeout());
      if (bm.status_line != "00P" && bm.status_line != "02R")
        throw DriverError("BM: laser cannot be switched on (status '" + bm.status_line + "')");
      const std::string command = scip::gd_command(request);
      const scip::Frame f = transact(command, reply_timeout());
      scip::ScanDecodeResult d = scip::decode_scan_frame(f, request, false, info_.parameters);
      if (d.ok()) {
        d.scan.host_time = std::chrono::system_clock::now();
        ++stats_.scans;
        return d.scan;
      }
      if (d.error == scip::DecodeError::kBadStatus && f.status() >= "01" && f.status() <= "07")
        throw DriverError(command + " refused: status " + f.status());
      count_decode_failure(d);
      last = d.detail;
    } catch (const Lost&) {
      emit(DriverEventKind::kDisconnected, options_.device);
      drop_port();
      last = "disconnect";
    } catch (const TimedOut&) {
      emit(DriverEventKind::kTimeout, "GD reply");
      drop_port();
      last = "timeout";
    }
  }
  throw DriverError("no whole scan after " + std::to_string(options_.max_reconnect_attempts) +
                    " attempts: " + last);
}

std::size_t UrgDriver::stream(scip::ScanRequest request, std::size_t count,
                              const ScanHandler& on_scan) {
  request.scans = 0;
  if (const std::string why = request.validate(); !why.empty())
    throw DriverError("scan request: " + why);
  stop_requested_ = false;
  if (!port_) connect();
  std::size_t delivered = 0;
  const milliseconds frame_timeout =
      ms_of(info_.parameters.scan_period_s() * (request.interval + 1) + options_.scan_timeout_s);
  constexpr std::size_t kCountDigits = 13;  // M?ssss eeee cc i: the count follows
  auto done = [&] { return stop_requested_ || (count != 0 && delivered >= count); };
  while (!done()) {
    try {
      if (!port_) reconnect("a fault");
      const std::size_t left = count == 0 ? 0 : count - delivered;
      request.scans = left > 99 ? 0 : static_cast<int>(left);
      const std::string command = scip::md_command(request);
      const scip::Frame first = transact(command, reply_timeout());
      if (first.status_line != "00P") {
        if (first.status_ok()) throw DriverError(command + " refused: status " + first.status());
        emit(DriverEventKind::kMalformedFrame, "MD reply status '" + first.status_line + "'");
        continue;
      }
      streaming_ = true;
      for (;;) {
        const scip::Frame f = read_frame(frame_timeout);
        if (f.echo.size() != command.size() ||
            f.echo.compare(0, kCountDigits, command, 0, kCountDigits) != 0) {
          // Once the stream runs only its frames come: this is one mangled in its echo.
          ++stats_.dropped_scans;
          emit(DriverEventKind::kMalformedFrame, "echo '" + f.echo + "'");
          continue;
        }
        int remaining = -1;
        scip::ScanDecodeResult d =
            scip::decode_scan_frame(f, request, true, info_.parameters, &remaining);
        if (!d.ok()) {
          count_decode_failure(d);
          continue;
        }
        d.scan.host_time = std::chrono::system_clock::now();
        ++stats_.scans;
        ++delivered;
        if (!on_scan(d.scan)) stop_requested_ = true;
        if (done()) break;
        if (request.scans != 0 && remaining == 0) break;  // this MD is over: ask again
      }
      streaming_ = false;
    } catch (const Lost&) {
      emit(DriverEventKind::kDisconnected, options_.device + " while streaming");
      drop_port();
    } catch (const TimedOut&) {
      emit(DriverEventKind::kTimeout,
           "no scan within " + std::to_string(frame_timeout.count()) + " ms");
      drop_port();
    } catch (const DriverError&) {
      streaming_ = false;
      if (stop_requested_) break;  // stopped during a reconnect
      throw;
    }
  }
  streaming_ = false;
  if (port_) {
    try {
      transact("QT", reply_timeout());
    } catch (const Lost&) {
      drop_port();
    } catch (const TimedOut&) {
      drop_port();
    }
  }
  return delivered;
}

void UrgDriver::stop() {
  if (!port_) return;
  try {
    const scip::Frame f = transact("QT", reply_timeout());
    if (f.status_line != "00P") throw DriverError("QT: status '" + f.status_line + "'");
  } catch (const Lost&) {
    drop_port();
    throw DriverError(options_.device + ": device vanished");
  } catch (const TimedOut&) {
    throw DriverError(options_.device + ": no reply to QT");
  }
}

void UrgDriver::reset() {
  if (!port_) connect();
  try {
    const scip::Frame f = transact("RS", reply_timeout());
    if (f.status_line != "00P") throw DriverError("RS: status '" + f.status_line + "'");
  } catch (const Lost&) {
    drop_port();
    throw DriverError(options_.device + ": device vanished");
  } catch (const TimedOut&) {
    throw DriverError(options_.device + ": no reply to RS");
  }
}

void UrgDriver::close() {
  if (!port_) return;
  try {
    transact("QT", milliseconds(200));
  } catch (...) {
  }
  drop_port();
}

}  // namespace osr::lrf
