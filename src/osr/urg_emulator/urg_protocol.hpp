#pragma once
// A URG-04LX's side of SCIP 2.0 (ALGORITHMS.md §5.2, ../shared/SCIP2.md §6): the device's
// state machine, with time passed in and no I/O. It answers each command line and produces
// the MD/MS frames due at a given time.

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "osr/core/urg_parameters.hpp"
#include "osr/lrf/scip_codec.hpp"
#include "osr/urg_emulator/range_source.hpp"

namespace osr::urg_emulator {

// The VV/II texts (of a real URG-04LX-UG01, SCIP2.md §6 C-VV).
struct UrgIdentity {
  std::string vendor = "Hokuyo Automatic Co.,Ltd.";
  std::string product = "SOKUIKI Sensor URG-04LX-UG01(Simple-URG)";
  std::string firmware = "3.4.03(17/Dec./2012)";
  std::string protocol = "SCIP 2.0";
  std::string serial = "H1510998";
  std::string model = "URG-04LX-UG01(Hokuyo Automatic Co.,Ltd.)";  // PP/II MODL
};

// One scan frame the device sent.
struct SentScan {
  std::uint64_t scan_index = 0;       // the device's scan counter
  std::uint32_t timestamp_ms = 0;     // the 24-bit timestamp sent
  std::vector<std::uint16_t> values;  // the values sent (after clustering)
  std::string bytes;                  // the frame as encoded (before any injected fault)
};

class UrgProtocol {
 public:
  // `scan_period_s` = 0 takes 60/SCAN of `urg` (100 ms); tests may run faster.
  UrgProtocol(UrgParameters urg, UrgIdentity identity, RangeSource& ranges,
              double scan_period_s = 0.0);

  // The reply bytes to one command line (terminator removed) received at `now_s` seconds
  // since power-up. Empty lines give no reply; nor does a GD/GS that is accepted: its frame
  // comes from due_frames once the mirror's next scan is done, as on the device.
  std::string handle(std::string_view line, double now_s);
  // The MD/MS frames and GD/GS replies due by `now_s`, in order.
  std::vector<SentScan> due_frames(double now_s);
  // When the next frame is due (infinity when none is).
  double next_due_s() const;
  // Power cycle: laser off, no stream, timer zero at `now_s`, SCIP 1.1 if so configured.
  void power_on(double now_s);
  // Boot speaking SCIP 1.1 (as an unconfigured URG-04LX can), until the host sends SCIP2.0.
  void set_boot_in_scip1(bool on) { boot_scip1_ = on; }
  bool speaks_scip2() const { return !scip1_; }

  bool laser_on() const { return laser_on_; }
  bool streaming() const { return streaming_; }
  double scan_period_s() const { return period_s_; }

 private:
  struct CommandHandlers;  // one handler per SCIP command (urg_protocol.cpp)

  std::string reply_key_values(std::string_view echo, const std::vector<std::string>& lines);
  SentScan make_scan(double t_s, const lrf::scip::ScanRequest& r, std::string_view echo,
                     std::string_view status);
  std::uint32_t timer_ms(double t_s) const;
  // When the mirror's next scan starts at or after `t_s` (it turns from power-up on).
  double next_scan_start(double t_s) const;

  struct PendingReply {
    double due_s;  // when the scan it carries is done
    SentScan scan;
  };

  UrgParameters urg_;
  UrgIdentity id_;
  RangeSource& ranges_;
  double period_s_;
  double timer_zero_s_ = 0.0;
  bool laser_on_ = false;
  bool time_adjust_ = false;
  bool boot_scip1_ = false;
  bool scip1_ = false;
  bool streaming_ = false;
  lrf::scip::ScanRequest stream_;
  std::string stream_echo_;
  int stream_left_ = 0;     // frames still to send (finite MD), or −1 for unlimited
  int skip_ = 0;            // scans to skip before the next frame (scan interval)
  double next_scan_s_ = 0;  // time of the next scan of the mirror
  std::uint64_t scan_index_ = 0;
  std::vector<PendingReply> pending_;  // GD/GS replies waiting for their scan, in order
};

}  // namespace osr::urg_emulator
