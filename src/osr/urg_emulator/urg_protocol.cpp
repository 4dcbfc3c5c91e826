#include "osr/urg_emulator/urg_protocol.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::urg_emulator {

namespace scip = lrf::scip;

UrgProtocol::UrgProtocol(UrgParameters urg, UrgIdentity identity, RangeSource& ranges,
                         double scan_period_s)
    : urg_(std::move(urg)),
      id_(std::move(identity)),
      ranges_(ranges),
      period_s_(scan_period_s > 0 ? scan_period_s : urg_.scan_period_s()) {
  require_valid(urg_, "UrgProtocol");
}

void UrgProtocol::power_on(double now_s) {
  timer_zero_s_ = now_s;
  pending_.clear();
  laser_on_ = false;
  time_adjust_ = false;
  streaming_ = false;
  scip1_ = boot_scip1_;
}

std::uint32_t UrgProtocol::timer_ms(double t_s) const {
  // A nanosecond of slack: a scan time computed as zero + k·period lands on its millisecond.
  const double ms = std::floor((t_s - timer_zero_s_) * 1000.0 + 1e-6);
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::max(0.0, ms)) & 0xFFFFFF);
}

std::string UrgProtocol::reply_key_values(std::string_view echo,
                                          const std::vector<std::string>& lines) {
  return scip::encode_reply(echo, "00", lines);
}

SentScan UrgProtocol::make_scan(double t_s, const scip::ScanRequest& r, std::string_view echo,
                                std::string_view status) {
  std::vector<std::uint16_t> steps;
  ranges_.measure(urg_, scan_index_, t_s, steps);
  SentScan s;
  s.scan_index = scan_index_;
  s.timestamp_ms = timer_ms(t_s);
  const int c = std::max(1, r.cluster);
  const int ceiling = r.encoding == scip::Encoding::kTwoChar ? 4095 : 65535;
  for (int first = r.start_step; first <= r.end_step; first += c) {
    // A cluster reports the smallest valid range of its steps, else the first step's code.
    int best = -1;
    const int last = std::min(first + c - 1, r.end_step);
    for (int step = first; step <= last; ++step) {
      const int v = step <= kLastStep ? steps[static_cast<std::size_t>(step)] : 19;
      if (v >= urg_.min_range_mm && (best < urg_.min_range_mm || v < best)) best = v;
    }
    if (best < 0) best = first <= kLastStep ? steps[static_cast<std::size_t>(first)] : 19;
    s.values.push_back(static_cast<std::uint16_t>(std::min(best, ceiling)));
  }
  s.bytes = scip::encode_scan_frame(echo, status, s.timestamp_ms, s.values, r.encoding);
  return s;
}

// One command line being answered: a handler per SCIP command (SCIP2.md §6), each changing the
// device's state as the command does and returning the reply bytes.
struct UrgProtocol::CommandHandlers {
  UrgProtocol& device;
  const scip::Command& cmd;
  const std::string& echo;  // the command line as received
  double now_s;             // when it was received, seconds since power-up

  // A reply of the echo and `code` alone.
  std::string status(std::string_view code) const { return scip::encode_reply(echo, code); }

  // In SCIP 1.1 only SCIP2.0 is understood: it switches to 2.0; anything else gets status E.
  std::string in_scip1() const {
    // SCIP 1.1 answers what it does not know with a one-character status, which is how a
    // host tells the versions apart (SCIP2.md §1) [INF: the 1.1 reply texts are not modelled].
    if (cmd.symbol != "SCIP2.0") return echo + "\nE\n\n";
    device.scip1_ = false;
    return echo + "\n0\n\n";
  }

  // VV: vendor, product, firmware, protocol, serial number.
  std::string vv() const {
    const UrgIdentity& id = device.id_;
    return device.reply_key_values(
        echo, {scip::key_value_line("VEND", id.vendor), scip::key_value_line("PROD", id.product),
               scip::key_value_line("FIRM", id.firmware), scip::key_value_line("PROT", id.protocol),
               scip::key_value_line("SERI", id.serial)});
  }

  // PP: the model and its range and step parameters (UrgParameters).
  std::string pp() const {
    const UrgParameters& urg = device.urg_;
    return device.reply_key_values(
        echo, {scip::key_value_line("MODL", device.id_.model),
               scip::key_value_line("DMIN", std::to_string(urg.min_range_mm)),
               scip::key_value_line("DMAX", std::to_string(urg.max_range_mm)),
               scip::key_value_line("ARES", std::to_string(urg.angular_resolution)),
               scip::key_value_line("AMIN", std::to_string(urg.first_step)),
               scip::key_value_line("AMAX", std::to_string(urg.last_step)),
               scip::key_value_line("AFRT", std::to_string(urg.front_step)),
               scip::key_value_line("SCAN", std::to_string(urg.scan_rpm))});
  }

  // II: model, laser state, motor speed, mode, bit rate, timer and status.
  std::string ii() const {
    return device.reply_key_values(
        echo,
        {scip::key_value_line("MODL", device.id_.model),
         scip::key_value_line("LASR", device.laser_on_ ? "ON" : "OFF"),
         scip::key_value_line("SCSP", "Initial(" + std::to_string(device.urg_.scan_rpm) + "[rpm])"),
         scip::key_value_line("MESM", "Measuring by Normal Mode"),
         scip::key_value_line("SBPS", "USB only"),
         scip::key_value_line("TIME", scip::encode(device.timer_ms(now_s), 4)),
         scip::key_value_line("STAT", "Stable 000 no error.")});
  }

  // BM: laser on (02 when it already was).
  std::string bm() const {
    if (device.laser_on_) return status("02");
    device.laser_on_ = true;
    return status("00");
  }

  // QT: laser off and any stream stopped; RS also sets the timer back to zero.
  std::string qt_or_rs() const {
    device.laser_on_ = false;
    device.streaming_ = false;
    device.pending_.clear();
    if (cmd.symbol == "RS") device.timer_zero_s_ = now_s;
    return status("00");
  }

  // TM0 enters time-adjust mode (laser off, stream stopped), TM1 reads the timer there, TM2
  // leaves it; out of order: 02/03/04, other parameters: 01.
  std::string tm() const {
    if (cmd.params == "0") {
      if (device.time_adjust_) return status("02");
      device.time_adjust_ = true;
      device.laser_on_ = false;
      device.streaming_ = false;
      return status("00");
    }
    if (cmd.params == "1") {
      if (!device.time_adjust_) return status("04");
      return scip::encode_reply(echo, "00",
                                {scip::with_checksum(scip::encode(device.timer_ms(now_s), 4))});
    }
    if (cmd.params == "2") {
      if (!device.time_adjust_) return status("03");
      device.time_adjust_ = false;
      return status("00");
    }
    return status("01");
  }

  // SS: a bit rate of six digits is accepted (and has no effect on a pty); else 0C.
  std::string ss() const { return status(cmd.params.size() != 6 ? "0C" : "00"); }

  // MD/MS (stream) and GD/GS (one scan): bad parameters get their error status, steps beyond
  // the last one 04.
  std::string scan(bool single) const {
    const scip::ParsedScanCommand p = scip::parse_scan_command(cmd);
    if (!p.error_status.empty()) return status(p.error_status);
    if (p.request.end_step > kLastStep) return status("04");
    return single ? one_scan(p.request) : start_stream(p.request);
  }

  // GD/GS: the scan frame of the mirror's next turn, sent when that scan is done (from
  // due_frames), or 10 at once when the laser is off.
  std::string one_scan(const scip::ScanRequest& request) const {
    if (!device.laser_on_) return status("10");
    const double t =
        device.streaming_ ? std::max(now_s, device.next_scan_s_) : device.next_scan_start(now_s);
    SentScan s = device.make_scan(t, request, echo, "00");
    ++device.scan_index_;
    // The data is whole when the mirror has passed the request's last step.
    const double done =
        t + device.period_s_ * (request.end_step + 1) / std::max(1, device.urg_.angular_resolution);
    device.pending_.push_back({done, std::move(s)});
    return {};
  }

  // MD/MS: the stream starts (its frames come from due_frames); the reply acknowledges it.
  std::string start_stream(const scip::ScanRequest& request) const {
    device.laser_on_ = true;  // MD/MS switch the laser on by themselves
    device.streaming_ = true;
    device.stream_ = request;
    device.stream_echo_ = echo;
    device.stream_left_ = request.scans == 0 ? -1 : request.scans;
    device.skip_ = 0;
    // The first scan starts one period after the command, on the mirror's rhythm.
    device.next_scan_s_ = now_s + device.period_s_;
    return status("00");
  }
};

std::string UrgProtocol::handle(std::string_view line, double now_s) {
  if (line.empty()) return {};
  const scip::Command cmd = scip::parse_command(line);
  const std::string echo(line);
  const CommandHandlers on{*this, cmd, echo, now_s};
  if (scip1_) return on.in_scip1();
  if (cmd.has_tag && cmd.tag.size() > 16) return on.status("0G");
  if (time_adjust_ && cmd.symbol != "TM") return on.status("0B");

  const std::string& symbol = cmd.symbol;
  const bool bare = cmd.params.empty();
  if (symbol == "SCIP2.0") return on.status("0E");  // already in 2.0
  if (symbol == "VV" && bare) return on.vv();
  if (symbol == "PP" && bare) return on.pp();
  if (symbol == "II" && bare) return on.ii();
  if (symbol == "BM" && bare) return on.bm();
  if ((symbol == "QT" || symbol == "RS") && bare) return on.qt_or_rs();
  if (symbol == "TM") return on.tm();
  if (symbol == "SS") return on.ss();
  if (symbol == "MD" || symbol == "MS") return on.scan(false);
  if (symbol == "GD" || symbol == "GS") return on.scan(true);
  return on.status("0E");  // undefined command
}

double UrgProtocol::next_scan_start(double t_s) const {
  // A small tolerance, so that a time on a scan boundary is that scan's.
  const double turns = std::ceil((t_s - timer_zero_s_) / period_s_ - 1e-9);
  return timer_zero_s_ + std::max(0.0, turns) * period_s_;
}

std::vector<SentScan> UrgProtocol::due_frames(double now_s) {
  std::vector<SentScan> out;
  while (!pending_.empty() && pending_.front().due_s <= now_s) {
    out.push_back(std::move(pending_.front().scan));
    pending_.erase(pending_.begin());
  }
  while (streaming_ && next_scan_s_ <= now_s) {
    const double t = next_scan_s_;
    next_scan_s_ += period_s_;
    if (skip_ > 0) {
      --skip_;
      ++scan_index_;
      continue;
    }
    skip_ = stream_.interval;
    std::string echo = stream_echo_;
    if (stream_left_ > 0) --stream_left_;
    // Digits 13–14 of the echo: the scans still to come (00 throughout when unlimited).
    const int left = stream_left_ < 0 ? 0 : stream_left_;
    echo[13] = static_cast<char>('0' + left / 10);
    echo[14] = static_cast<char>('0' + left % 10);
    out.push_back(make_scan(t, stream_, echo, "99"));
    ++scan_index_;
    if (stream_left_ == 0) {
      streaming_ = false;
      laser_on_ = false;  // off after the last requested scan
    }
  }
  return out;
}

double UrgProtocol::next_due_s() const {
  double due = streaming_ ? next_scan_s_ : std::numeric_limits<double>::infinity();
  if (!pending_.empty()) due = std::min(due, pending_.front().due_s);
  return due;
}

}  // namespace osr::urg_emulator
