#include "osr/head/hardware_head.hpp"

#include <thread>

namespace osr::head {
namespace {

using Clock = std::chrono::steady_clock;

bool same(const geometry::MotorPulses& a, const geometry::MotorPulses& b) {
  return a.pan == b.pan && a.tilt == b.tilt && a.roll == b.roll;
}

std::string pulses_text(const geometry::MotorPulses& p) {
  return std::to_string(p.pan) + "/" + std::to_string(p.tilt) + "/" + std::to_string(p.roll);
}

}  // namespace

std::string HardwareHeadOptions::validate() const {
  if (!(move_timeout_s > 0 && move_timeout_s <= 600)) return "move_timeout_s must be in (0, 600]";
  if (!(poll_s > 0 && poll_s <= 1)) return "poll_s must be in (0, 1]";
  if (move_tries < 1 || move_tries > 10) return "move_tries must be in 1 … 10";
  return {};
}

HardwareHead::HardwareHead(const geometry::HeadGeometry& geometry,
                           std::unique_ptr<StereoCamera> cameras,
                           std::unique_ptr<MotorController> motors,
                           std::unique_ptr<lrf::UrgDriver> urg, const HardwareHeadOptions& options)
    : geometry_(geometry),
      cameras_(std::move(cameras)),
      motors_(std::move(motors)),
      urg_(std::move(urg)),
      options_(options),
      opened_(Clock::now()) {
  require_valid(options_, "HardwareHead");
  require_valid(geometry_, "HardwareHead: geometry");
  OSR_CHECK(cameras_ && motors_ && urg_, "HardwareHead needs cameras, motors and a URG");
  cameras_->set_fault_handler([this](const FaultReport& f) { record(f); });
  motors_->set_fault_handler([this](const FaultReport& f) { record(f); });
  urg_->set_event_handler([this](const lrf::DriverEvent& e) {
    record({FaultSource::kLrf, std::string(lrf::to_string(e.kind)) + ": " + e.detail, true});
  });
  try {
    if (!urg_->connected()) urg_->connect();
  } catch (const lrf::DeviceError& e) {
    throw HardwareFault(FaultSource::kLrf, e.what());
  }
  urg_parameters_ = urg_->info().parameters;
  pulses_ = motors_->state().pulses;
}

HardwareHead::~HardwareHead() {
  motors_->stop();
  try {
    urg_->close();
  } catch (const std::exception&) {  // closing a port that is gone: nothing left to do
  }
}

Duration HardwareHead::now() const { return Clock::now() - opened_; }

void HardwareHead::wait(Duration duration) {
  if (duration.count() > 0) std::this_thread::sleep_for(duration);
}

geometry::MotorAngles HardwareHead::angles() const {
  return geometry_.kinematics.angles_from_pulses(pulses_);
}

std::optional<Duration> HardwareHead::move_to(const geometry::MotorAngles& target) {
  if (!geometry_.kinematics.within_limits(target)) return std::nullopt;
  const geometry::MotorPulses goal = geometry_.kinematics.pulses_from_angles(target);
  const Clock::time_point start = Clock::now();
  for (int attempt = 1;; ++attempt) {
    motors_->move_to(goal);
    const Clock::time_point deadline =
        Clock::now() +
        std::chrono::microseconds(static_cast<long long>(options_.move_timeout_s * 1e6));
    MotorState s = motors_->state();
    while (s.moving) {
      if (Clock::now() > deadline) {
        motors_->stop();
        throw HardwareFault(FaultSource::kMotor, "still moving after " +
                                                     std::to_string(options_.move_timeout_s) +
                                                     " s towards " + pulses_text(goal));
      }
      std::this_thread::sleep_for(
          std::chrono::microseconds(static_cast<long long>(options_.poll_s * 1e6)));
      s = motors_->state();
    }
    pulses_ = s.pulses;
    if (same(s.pulses, goal)) return Clock::now() - start;
    const std::string lost =
        "lost steps: stopped at " + pulses_text(s.pulses) + ", wanted " + pulses_text(goal);
    if (attempt >= options_.move_tries) throw HardwareFault(FaultSource::kMotor, lost);
    record({FaultSource::kMotor, lost + "; moving again", true});
  }
}

StereoFrame HardwareHead::grab_stereo() {
  const StereoGrab g = cameras_->grab();
  StereoFrame frame;
  frame.left = g.left;
  frame.right = g.right;
  frame.time = g.time - opened_;
  frame.angles = angles();
  return frame;
}

double HardwareHead::scan_time_s(const lrf::Scan& scan) {
  // The counter wraps every 2^24 ms (4.6 h): unwrap against the last value.
  constexpr std::int64_t kWrap = std::int64_t{1} << 24;
  std::int64_t ms = scan.device_time_ms;
  if (have_offset_) {
    while (ms + kWrap / 2 < last_device_ms_) ms += kWrap;
  }
  last_device_ms_ = ms;
  if (!have_offset_) {
    // The reply is whole one scan period after the first step was measured.
    const double arrived_s = to_seconds(Clock::now() - opened_);
    device_offset_s_ = arrived_s - urg_parameters_.scan_period_s() - ms * 1e-3;
    have_offset_ = true;
  }
  return ms * 1e-3 + device_offset_s_;
}

lrf::RawScanLine HardwareHead::scan() {
  lrf::scip::ScanRequest request;
  request.start_step = urg_parameters_.first_step;
  request.end_step = urg_parameters_.last_step;
  lrf::RawScanLine line;
  const geometry::MotorAngles before = angles();
  lrf::Scan s;
  try {
    s = urg_->single_scan(request);
  } catch (const lrf::DeviceError& e) {
    throw HardwareFault(FaultSource::kLrf, e.what());
  }
  // The head stands still during a stepped sweep; read the counts again to be sure.
  pulses_ = motors_->state().pulses;
  const geometry::MotorAngles after = angles();
  line.time_s = scan_time_s(s);
  line.pan = before.alpha;
  line.tilt_start = before.beta;
  line.tilt_end = after.beta;
  line.roll = before.gamma;
  line.ranges_mm = s.ranges_mm;
  return line;
}

}  // namespace osr::head
