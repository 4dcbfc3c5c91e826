#pragma once
// A scripted URG-04LX behind the driver's SerialTransport seam, for tests: FakeUrgPeer answers
// SCIP 2.0 (../shared/SCIP2.md §6) with replies encoded by scip_codec, synchronously, as the
// host writes its command lines, and injects faults on demand (no reply, garbage, a wrong sum,
// a hang-up, opens that fail). FakeSerialTransport is one opened port onto the peer; the peer
// outlives the ports, so a driver that re-opens finds the same device. No threads; the only
// waiting is a read that finds nothing due, which sleeps for the timeout the host asked for.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "osr/core/urg_parameters.hpp"
#include "osr/lrf/scip_codec.hpp"
#include "osr/lrf/serial_port.hpp"

namespace osr::lrf::testing {

enum class FakeFault {
  kNoReply,      // a command is lost on the way (not executed, no reply); a scan frame is not sent
                 // and the stream stalls until the host's next command or a re-open
  kGarbage,      // the reply or frame is replaced by non-ASCII noise and an empty line
  kBadChecksum,  // the reply's last line has a wrong sum (a data line, a KEY:value line, or
                 // the status line of a reply without lines)
  kHangUp,       // the port vanishes instead of replying: this port's reads and writes give
                 // kClosed; the next open finds the device powered up afresh
};

class FakeUrgPeer;

// One open port onto a FakeUrgPeer (borrowed: the peer must outlive it).
class FakeSerialTransport final : public SerialTransport {
 public:
  FakeSerialTransport(FakeUrgPeer& peer, int generation) : peer_(peer), generation_(generation) {}
  IoStatus read(char* buffer, std::size_t max, std::chrono::milliseconds timeout,
                std::size_t* got) override;
  IoStatus write(std::string_view bytes, std::chrono::milliseconds timeout) override;
  void discard_input() override;
  std::string name() const override { return "fake-urg"; }

 private:
  FakeUrgPeer& peer_;
  int generation_;  // the peer's open count when this port was opened
};

class FakeUrgPeer {
 public:
  // The range in mm the device measures at `step` (0..768) in its scan number `scan_index`.
  using Ranges = std::function<std::uint16_t(int step, std::uint64_t scan_index)>;

  static constexpr int kLastDeviceStep = 768;  // the URG-04LX's last step (SCIP2.md §8)
  static constexpr char kOpenError[] = "fake-urg: no such device";

  // `parameters` is what PP reports; scans are 60/SCAN s apart on the device's clock.
  explicit FakeUrgPeer(UrgParameters parameters = {}) : parameters_(std::move(parameters)) {}

  // ---- Script ----------------------------------------------------------------------------
  void set_ranges(Ranges ranges) { ranges_ = std::move(ranges); }
  // Powers up speaking SCIP 1.1: every command but SCIP2.0 is answered with status "E".
  void boot_in_scip1() { scip1_ = true; }
  // BM answers status 01 (the laser cannot be switched on).
  void set_laser_broken(bool broken) { laser_broken_ = broken; }
  // The next `times` commands with this symbol ("GD", "QT", "PP", "SCIP2.0", …) get `fault`.
  void fail_next(const std::string& symbol, FakeFault fault, int times = 1) {
    for (int k = 0; k < times; ++k) command_faults_[symbol].push_back(fault);
  }
  // The frame that carries the device's scan number `scan_index` (GD/GS reply or MD/MS data
  // frame) gets `fault`.
  void fail_scan(std::uint64_t scan_index, FakeFault fault) { scan_faults_[scan_index] = fault; }
  // The next `n` opens fail with kOpenError.
  void fail_opens(int n) { opens_to_fail_ = n; }
  // Bytes a read hands out at most (odd, so that frames arrive cut mid-line).
  void set_read_chunk(std::size_t bytes) { read_chunk_ = std::max<std::size_t>(1, bytes); }

  // ---- What the host did -----------------------------------------------------------------
  const std::vector<std::string>& commands() const { return commands_; }  // lines, in order
  int open_attempts() const { return open_attempts_; }
  int opens() const { return generation_; }
  bool laser_on() const { return laser_on_; }
  bool streaming() const { return streaming_; }
  std::uint64_t scans_sent() const { return scans_sent_; }

  // ---- The seam --------------------------------------------------------------------------
  // An UrgDriver::Opener onto this peer.
  std::function<std::unique_ptr<SerialTransport>(std::string*)> opener() {
    return [this](std::string* error) { return open(error); };
  }
  std::unique_ptr<SerialTransport> open(std::string* error) {
    ++open_attempts_;
    if (opens_to_fail_ > 0) {
      --opens_to_fail_;
      if (error) *error = kOpenError;
      return nullptr;
    }
    if (hung_up_) power_on();
    hung_up_ = false;
    stalled_ = false;
    input_.clear();
    return std::make_unique<FakeSerialTransport>(*this, ++generation_);
  }

  IoStatus read(int generation, char* buffer, std::size_t max, std::chrono::milliseconds timeout,
                std::size_t* got) {
    *got = 0;
    if (generation != generation_ || hung_up_) return IoStatus::kClosed;
    if (output_.empty() && streaming_ && !stalled_) send_stream_frame();
    if (hung_up_) return IoStatus::kClosed;
    if (output_.empty()) {
      std::this_thread::sleep_for(timeout);  // nothing due: the host waits its timeout out
      return IoStatus::kTimeout;
    }
    const std::size_t n = std::min({max, read_chunk_, output_.size()});
    std::memcpy(buffer, output_.data(), n);
    output_.erase(0, n);
    *got = n;
    return IoStatus::kOk;
  }

  IoStatus write(int generation, std::string_view bytes) {
    if (generation != generation_ || hung_up_) return IoStatus::kClosed;
    for (const char c : bytes) {
      if (c != '\n' && c != '\r') {
        input_ += c;
        continue;
      }
      const std::string line = std::move(input_);
      input_.clear();
      if (!line.empty()) handle(line);
      if (hung_up_) return IoStatus::kClosed;
    }
    return IoStatus::kOk;
  }

  void discard(int generation) {
    if (generation == generation_) output_.clear();
  }

 private:
  void power_on() {
    laser_on_ = false;
    streaming_ = false;
    output_.clear();
  }

  std::uint32_t timestamp_ms(std::uint64_t scan_index) const {
    const std::uint64_t period_ms = 60000 / static_cast<std::uint64_t>(parameters_.scan_rpm);
    return static_cast<std::uint32_t>((scan_index * period_ms) & 0xFFFFFF);
  }

  // One value per cluster: the smallest valid range of its steps, else the first step's code.
  std::vector<std::uint16_t> measure(const scip::ScanRequest& r, std::uint64_t scan_index) const {
    std::vector<std::uint16_t> values;
    const int cluster = std::max(1, r.cluster);
    const int ceiling = r.encoding == scip::Encoding::kTwoChar ? 4095 : 65535;
    for (int first = r.start_step; first <= r.end_step; first += cluster) {
      int best = -1;
      for (int step = first; step <= std::min(first + cluster - 1, r.end_step); ++step) {
        const int v = ranges_(step, scan_index);
        if (v >= parameters_.min_range_mm && (best < parameters_.min_range_mm || v < best))
          best = v;
      }
      if (best < 0) best = ranges_(first, scan_index);
      values.push_back(static_cast<std::uint16_t>(std::min(best, ceiling)));
    }
    return values;
  }

  // Sends `bytes` as the reply, with `fault` (if any) applied.
  void reply(std::string bytes, const FakeFault* fault) {
    if (fault && *fault == FakeFault::kGarbage) bytes = "\x15\xfe\x80 line noise \x07\n\n";
    if (fault && *fault == FakeFault::kBadChecksum) {
      // The sum character ends the last line, just before the frame's closing "\n\n".
      char& sum = bytes[bytes.size() - 3];
      sum = static_cast<char>(((sum - 0x30 + 1) & 0x3F) + 0x30);
    }
    output_ += bytes;
  }

  const FakeFault* take_command_fault(const std::string& symbol) {
    auto it = command_faults_.find(symbol);
    if (it == command_faults_.end() || it->second.empty()) return nullptr;
    taken_ = it->second.front();
    it->second.pop_front();
    return &taken_;
  }

  // The fault of the scan about to be sent, if any; kNoReply and kHangUp take effect here and
  // return true (nothing is sent).
  bool scan_lost(std::uint64_t scan_index, const FakeFault** fault) {
    *fault = nullptr;
    auto it = scan_faults_.find(scan_index);
    if (it == scan_faults_.end()) return false;
    taken_ = it->second;
    scan_faults_.erase(it);
    if (taken_ == FakeFault::kNoReply) {
      stalled_ = true;
      return true;
    }
    if (taken_ == FakeFault::kHangUp) {
      hung_up_ = true;
      return true;
    }
    *fault = &taken_;
    return false;
  }

  void send_stream_frame() {
    const std::uint64_t index = next_scan_;
    next_scan_ += static_cast<std::uint64_t>(stream_.interval) + 1;  // skipped scans
    const FakeFault* fault = nullptr;
    if (stream_left_ > 0) --stream_left_;
    const int remaining = stream_left_ < 0 ? 0 : stream_left_;
    if (stream_left_ == 0) {  // the last scan asked for: the laser goes off after it
      streaming_ = false;
      laser_on_ = false;
    }
    if (scan_lost(index, &fault)) return;
    std::string echo = stream_echo_;
    const char digits[3] = {static_cast<char>('0' + remaining / 10),
                            static_cast<char>('0' + remaining % 10), '\0'};
    echo.replace(13, 2, digits);
    ++scans_sent_;
    reply(scip::encode_scan_frame(echo, "99", timestamp_ms(index), measure(stream_, index),
                                  stream_.encoding),
          fault);
  }

  void handle(const std::string& line) {
    commands_.push_back(line);
    stalled_ = false;
    const scip::Command cmd = scip::parse_command(line);
    const FakeFault* fault = take_command_fault(cmd.symbol);
    if (fault && *fault == FakeFault::kNoReply) return;
    if (fault && *fault == FakeFault::kHangUp) {
      hung_up_ = true;
      return;
    }
    if (scip1_) {
      // SCIP 1.1 answers what it does not know with a one-character status (SCIP2.md §1).
      if (cmd.symbol != "SCIP2.0") return reply(line + "\nE\n\n", fault);
      scip1_ = false;
      return reply(scip::encode_reply(line, "00"), fault);
    }
    const auto kv = [](const char* key, const std::string& value) {
      return scip::key_value_line(key, value);
    };
    if (cmd.symbol == "SCIP2.0") return reply(scip::encode_reply(line, "0E"), fault);
    if (cmd.symbol == "QT" || cmd.symbol == "RS") {
      laser_on_ = false;
      streaming_ = false;
      return reply(scip::encode_reply(line, "00"), fault);
    }
    if (cmd.symbol == "BM") {
      if (laser_broken_) return reply(scip::encode_reply(line, "01"), fault);
      const bool was_on = laser_on_;
      laser_on_ = true;
      return reply(scip::encode_reply(line, was_on ? "02" : "00"), fault);
    }
    if (cmd.symbol == "VV")
      return reply(scip::encode_reply(line, "00",
                                      {kv("VEND", "Hokuyo Automatic Co.,Ltd."),
                                       kv("PROD", "SOKUIKI Sensor URG-04LX-UG01(Simple-URG)"),
                                       kv("FIRM", "3.4.03(17/Dec./2012)"), kv("PROT", "SCIP 2.0"),
                                       kv("SERI", "H1510998")}),
                   fault);
    if (cmd.symbol == "PP") {
      const UrgParameters& p = parameters_;
      return reply(
          scip::encode_reply(
              line, "00",
              {kv("MODL", p.model), kv("DMIN", std::to_string(p.min_range_mm)),
               kv("DMAX", std::to_string(p.max_range_mm)),
               kv("ARES", std::to_string(p.angular_resolution)),
               kv("AMIN", std::to_string(p.first_step)), kv("AMAX", std::to_string(p.last_step)),
               kv("AFRT", std::to_string(p.front_step)), kv("SCAN", std::to_string(p.scan_rpm))}),
          fault);
    }
    if (cmd.symbol == "II")
      return reply(scip::encode_reply(
                       line, "00",
                       {kv("MODL", parameters_.model), kv("LASR", laser_on_ ? "ON" : "OFF"),
                        kv("SCSP", "Initial(" + std::to_string(parameters_.scan_rpm) + "[rpm])"),
                        kv("MESM", "Measuring by Normal Mode"), kv("SBPS", "USB only"),
                        kv("TIME", scip::encode(timestamp_ms(next_scan_), 4)),
                        kv("STAT", "Sensor works well.")}),
                   fault);
    const bool single = cmd.symbol == "GD" || cmd.symbol == "GS";
    if (single || cmd.symbol == "MD" || cmd.symbol == "MS") {
      const scip::ParsedScanCommand parsed = scip::parse_scan_command(cmd);
      std::string status = parsed.error_status;
      if (status.empty() && parsed.request.end_step > kLastDeviceStep) status = "04";
      if (status.empty() && single && !laser_on_) status = "10";
      if (!status.empty()) return reply(scip::encode_reply(line, status), fault);
      if (!single) {
        stream_ = parsed.request;
        stream_echo_ = line;
        stream_left_ = parsed.request.scans == 0 ? -1 : parsed.request.scans;
        streaming_ = true;
        laser_on_ = true;
        return reply(scip::encode_reply(line, "00"), fault);
      }
      const std::uint64_t index = next_scan_++;
      const FakeFault* scan_fault = nullptr;
      if (scan_lost(index, &scan_fault)) return;
      ++scans_sent_;
      return reply(scip::encode_scan_frame(line, "00", timestamp_ms(index),
                                           measure(parsed.request, index), parsed.request.encoding),
                   fault ? fault : scan_fault);
    }
    reply(scip::encode_reply(line, "0E"), fault);  // undefined command
  }

  UrgParameters parameters_;
  Ranges ranges_ = [](int, std::uint64_t) { return std::uint16_t{1000}; };
  std::map<std::string, std::deque<FakeFault>> command_faults_;
  std::map<std::uint64_t, FakeFault> scan_faults_;
  FakeFault taken_ = FakeFault::kNoReply;  // the fault being applied
  int opens_to_fail_ = 0;
  std::size_t read_chunk_ = 61;

  std::vector<std::string> commands_;
  int open_attempts_ = 0;
  int generation_ = 0;  // opens that succeeded; the current port's generation
  std::uint64_t scans_sent_ = 0;

  std::string input_;   // host → device, an unfinished line
  std::string output_;  // device → host, not read yet
  bool scip1_ = false;
  bool laser_broken_ = false;
  bool laser_on_ = false;
  bool hung_up_ = false;
  bool stalled_ = false;
  bool streaming_ = false;
  scip::ScanRequest stream_;
  std::string stream_echo_;
  int stream_left_ = 0;          // MD/MS frames still to send, −1 for unlimited
  std::uint64_t next_scan_ = 0;  // the device's scan counter (the mirror turns per scan sent)
};

inline IoStatus FakeSerialTransport::read(char* buffer, std::size_t max,
                                          std::chrono::milliseconds timeout, std::size_t* got) {
  return peer_.read(generation_, buffer, max, timeout, got);
}
inline IoStatus FakeSerialTransport::write(std::string_view bytes, std::chrono::milliseconds) {
  return peer_.write(generation_, bytes);
}
inline void FakeSerialTransport::discard_input() { peer_.discard(generation_); }

}  // namespace osr::lrf::testing
