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
  laser_on_ = false;
  time_adjust_ = false;
  streaming_ = false;
  scip1_ = boot_scip1_;
}

std::uint32_t UrgProtocol::timer_ms(double t_s) const {
  const double ms = std::floor((t_s - timer_zero_s_) * 1000.0);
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

std::string UrgProtocol::handle(std::string_view line, double now_s) {
  if (line.empty()) return {};
  const scip::Command cmd = scip::parse_command(line);
  const std::string echo(line);
  if (scip1_) {
    // SCIP 1.1 answers what it does not know with a one-character status, which is how a
    // host tells the versions apart (SCIP2.md §1) [INF: the 1.1 reply texts are not modelled].
    if (cmd.symbol != "SCIP2.0") return echo + "\nE\n\n";
    scip1_ = false;
    return echo + "\n0\n\n";
  }
  if (cmd.has_tag && cmd.tag.size() > 16) return scip::encode_reply(echo, "0G");
  if (time_adjust_ && cmd.symbol != "TM") return scip::encode_reply(echo, "0B");

  if (cmd.symbol == "SCIP2.0") return scip::encode_reply(echo, "0E");  // already in 2.0
  if (cmd.symbol == "VV" && cmd.params.empty())
    return reply_key_values(
        echo,
        {scip::key_value_line("VEND", id_.vendor), scip::key_value_line("PROD", id_.product),
         scip::key_value_line("FIRM", id_.firmware), scip::key_value_line("PROT", id_.protocol),
         scip::key_value_line("SERI", id_.serial)});
  if (cmd.symbol == "PP" && cmd.params.empty())
    return reply_key_values(echo,
                            {scip::key_value_line("MODL", id_.model),
                             scip::key_value_line("DMIN", std::to_string(urg_.min_range_mm)),
                             scip::key_value_line("DMAX", std::to_string(urg_.max_range_mm)),
                             scip::key_value_line("ARES", std::to_string(urg_.angular_resolution)),
                             scip::key_value_line("AMIN", std::to_string(urg_.first_step)),
                             scip::key_value_line("AMAX", std::to_string(urg_.last_step)),
                             scip::key_value_line("AFRT", std::to_string(urg_.front_step)),
                             scip::key_value_line("SCAN", std::to_string(urg_.scan_rpm))});
  if (cmd.symbol == "II" && cmd.params.empty())
    return reply_key_values(
        echo, {scip::key_value_line("MODL", id_.model),
               scip::key_value_line("LASR", laser_on_ ? "ON" : "OFF"),
               scip::key_value_line("SCSP", "Initial(" + std::to_string(urg_.scan_rpm) + "[rpm])"),
               scip::key_value_line("MESM", "Measuring by Normal Mode"),
               scip::key_value_line("SBPS", "USB only"),
               scip::key_value_line("TIME", scip::encode(timer_ms(now_s), 4)),
               scip::key_value_line("STAT", "Stable 000 no error.")});
  if (cmd.symbol == "BM" && cmd.params.empty()) {
    if (laser_on_) return scip::encode_reply(echo, "02");
    laser_on_ = true;
    return scip::encode_reply(echo, "00");
  }
  if ((cmd.symbol == "QT" || cmd.symbol == "RS") && cmd.params.empty()) {
    laser_on_ = false;
    streaming_ = false;
    if (cmd.symbol == "RS") timer_zero_s_ = now_s;
    return scip::encode_reply(echo, "00");
  }
  if (cmd.symbol == "TM") {
    if (cmd.params == "0") {
      if (time_adjust_) return scip::encode_reply(echo, "02");
      time_adjust_ = true;
      laser_on_ = false;
      streaming_ = false;
      return scip::encode_reply(echo, "00");
    }
    if (cmd.params == "1") {
      if (!time_adjust_) return scip::encode_reply(echo, "04");
      return scip::encode_reply(echo, "00",
                                {scip::with_checksum(scip::encode(timer_ms(now_s), 4))});
    }
    if (cmd.params == "2") {
      if (!time_adjust_) return scip::encode_reply(echo, "03");
      time_adjust_ = false;
      return scip::encode_reply(echo, "00");
    }
    return scip::encode_reply(echo, "01");
  }
  if (cmd.symbol == "SS") {
    if (cmd.params.size() != 6) return scip::encode_reply(echo, "0C");
    return scip::encode_reply(echo, "00");
  }
  const bool md = cmd.symbol == "MD" || cmd.symbol == "MS";
  const bool gd = cmd.symbol == "GD" || cmd.symbol == "GS";
  if (md || gd) {
    const scip::ParsedScanCommand p = scip::parse_scan_command(cmd);
    if (!p.error_status.empty()) return scip::encode_reply(echo, p.error_status);
    if (p.request.end_step > kLastStep) return scip::encode_reply(echo, "04");
    if (gd) {
      if (!laser_on_) return scip::encode_reply(echo, "10");
      const double t = std::max(now_s, next_scan_s_);
      SentScan s = make_scan(t, p.request, echo, "00");
      ++scan_index_;
      return s.bytes;
    }
    laser_on_ = true;  // MD/MS switch the laser on by themselves
    streaming_ = true;
    stream_ = p.request;
    stream_echo_ = echo;
    stream_left_ = p.request.scans == 0 ? -1 : p.request.scans;
    skip_ = 0;
    // The first scan starts one period after the command, on the mirror's rhythm.
    next_scan_s_ = now_s + period_s_;
    return scip::encode_reply(echo, "00");
  }
  return scip::encode_reply(echo, "0E");  // undefined command
}

std::vector<SentScan> UrgProtocol::due_frames(double now_s) {
  std::vector<SentScan> out;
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
  return streaming_ ? next_scan_s_ : std::numeric_limits<double>::infinity();
}

}  // namespace osr::urg_emulator
