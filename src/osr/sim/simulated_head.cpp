#include "osr/sim/simulated_head.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"
#include "osr/sim/detail/appearance.hpp"

namespace osr::sim {
namespace {

head::Duration from_seconds(double s) {
  return std::chrono::duration_cast<head::Duration>(std::chrono::duration<double>(s));
}

}  // namespace

std::string MotorDynamics::validate() const {
  if (!(max_speed > 0) || !(max_acceleration > 0))
    return "max_speed and max_acceleration must be > 0";
  return {};
}

double MotorDynamics::move_time(double distance) const {
  const double d = std::abs(distance);
  if (d == 0) return 0.0;
  const double ramp = max_speed * max_speed / max_acceleration;  // distance of accel + decel
  if (d <= ramp) return 2.0 * std::sqrt(d / max_acceleration);   // triangular profile
  return d / max_speed + max_speed / max_acceleration;
}

std::string SimulatedHeadOptions::validate() const {
  for (const MotorDynamics* m : {&pan, &tilt, &roll})
    if (auto why = m->validate(); !why.empty()) return "motor: " + why;
  if (!(settle_s >= 0)) return "settle_s must be >= 0";
  if (!(frame_period_s > 0)) return "frame_period_s must be > 0";
  if (auto why = camera.validate(); !why.empty()) return "camera: " + why;
  if (auto why = urg_model.validate(); !why.empty()) return "urg: " + why;
  return {};
}

namespace {

// `geometry`, once the head's inputs are known to be valid: before the renderer is built
// from them.
const geometry::HeadGeometry& validated(const geometry::HeadGeometry& geometry,
                                        const UrgParameters& urg,
                                        const SimulatedHeadOptions& options) {
  require_valid(options, "SimulatedHead");
  require_valid(urg, "SimulatedHead: urg");
  require_valid(geometry, "SimulatedHead: geometry");
  return geometry;
}

}  // namespace

SimulatedHead::SimulatedHead(Scene scene, const geometry::HeadGeometry& geometry,
                             const UrgParameters& urg, const SimulatedHeadOptions& options,
                             const geometry::Transform& world_from_robot)
    : scene_(std::move(scene)),
      geometry_(validated(geometry, urg, options)),
      urg_(urg),
      options_(options),
      world_from_robot_(world_from_robot),
      renderer_(geometry, options.camera),
      pulses_(geometry.kinematics.pulses_from_angles({})),
      rng_(options.seed) {}

void SimulatedHead::wait(head::Duration duration) {
  if (duration.count() > 0) now_ += duration;
}

geometry::MotorAngles SimulatedHead::angles() const {
  return geometry_.kinematics.angles_from_pulses(pulses_);
}

std::optional<head::Duration> SimulatedHead::move_to(const geometry::MotorAngles& target) {
  if (!geometry_.kinematics.within_limits(target)) return std::nullopt;
  const geometry::MotorPulses goal = geometry_.kinematics.pulses_from_angles(target);
  const geometry::MotorAngles from = angles();
  const geometry::MotorAngles to = geometry_.kinematics.angles_from_pulses(goal);
  const double t = std::max({options_.pan.move_time(to.alpha - from.alpha),
                             options_.tilt.move_time(to.beta - from.beta),
                             options_.roll.move_time(to.gamma - from.gamma)});
  pulses_ = goal;
  const head::Duration took = from_seconds(t > 0 ? t + options_.settle_s : 0.0);
  now_ += took;
  return took;
}

void SimulatedHead::set_world_from_robot(const geometry::Transform& world_from_robot) {
  world_from_robot_ = world_from_robot;
}

head::StereoFrame SimulatedHead::grab_stereo() {
  head::StereoFrame frame;
  frame.time = now_;
  frame.angles = angles();
  scene_.set_time(head::to_seconds(now_));
  last_render_ = renderer_.render(scene_, world_from_robot_, frame.angles,
                                  detail::mix64(options_.seed * 0x9E37 + frames_++));
  frame.left = last_render_.left.bgr;
  frame.right = last_render_.right.bgr;
  now_ += from_seconds(options_.frame_period_s);
  return frame;
}

lrf::RawScanLine SimulatedHead::scan() {
  ScanPose pose;
  pose.world_from_robot = world_from_robot_;
  pose.start = angles();
  pose.tilt_end = pose.start.beta;
  pose.time_s = head::to_seconds(now_);
  SimulatedScanLine line =
      simulate_scan_line(scene_, geometry_.kinematics, urg_, options_.urg_model, pose, rng_);
  last_scan_truth_ = std::move(line.truth);
  now_ += from_seconds(urg_.scan_period_s());
  return line.line;
}

SimulatedTiltScan simulate_tilt_scan(SimulatedHead& head, const head::TiltSweep& sweep) {
  SimulatedTiltScan out;
  out.raw = head::tilt_scan(head, sweep, [&](int) { out.truth.push_back(head.last_scan_truth()); });
  out.grid = truth_point_grid(out.raw, out.truth, head.geometry().kinematics, head.urg());
  return out;
}

}  // namespace osr::sim
