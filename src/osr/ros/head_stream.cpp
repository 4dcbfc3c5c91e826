#include "osr/ros/head_stream.hpp"

#include <exception>

#include "osr/core/error.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/lrf/tilt_assembly.hpp"

namespace osr::ros {
namespace {

// Thrown from the line callback to end a sweep early when keep_going says stop.
struct StopStreaming {};

}  // namespace

std::string StreamOptions::validate() const {
  if (std::string bad = sweep.validate(); !bad.empty()) return "sweep: " + bad;
  if (frame_every_lines < 1) return "frame_every_lines must be >= 1";
  if (!(duration_s >= 0)) return "duration_s must be >= 0";
  if (measure)
    if (std::string bad = measurement.validate(); !bad.empty()) return "measurement: " + bad;
  return {};
}

StreamCounts stream_head(head::SensorHead& head, MessageObserver& observer,
                         const StreamOptions& options, const std::function<bool()>& keep_going,
                         const std::function<geometry::MotorAngles()>& pose) {
  require_valid(options, "stream_head");
  ObservedHead observed(head, observer);
  const double start_s = head::to_seconds(head.now());
  // The duration ends the stream between sweeps (a recording holds whole sweeps); keep_going
  // also ends it between lines (a node stops at once), and a part sweep is dropped.
  const auto time_left = [&] {
    return options.duration_s == 0 || head::to_seconds(head.now()) - start_s < options.duration_s;
  };
  const auto told_to_go_on = [&] { return !keep_going || keep_going(); };
  while (time_left() && told_to_go_on()) {
    const geometry::MotorAngles standard = pose ? pose() : geometry::kStandardHeadAngles;
    if (!observed.move_to(standard))
      throw InvalidOptions("stream_head: the head cannot reach the commanded angles");
    observer.on_state("frames", head::to_seconds(head.now()));
    observed.grab_stereo();
    geometry::MotorAngles sweep_start = standard;
    sweep_start.beta = options.sweep.beta_start;
    if (!observed.move_to(sweep_start))
      throw InvalidOptions("stream_head: the sweep's first line leaves the tilt motor's limits");
    observer.on_state("tilt_scan", head::to_seconds(head.now()));
    lrf::RawTiltScan raw;
    try {
      raw = head::tilt_scan(observed, options.sweep, [&](int line) {
        if ((line + 1) % options.frame_every_lines == 0) observed.grab_stereo();
        if (!told_to_go_on()) throw StopStreaming{};
      });
    } catch (const StopStreaming&) {
      break;
    }
    const PointGrid grid = lrf::assemble_tilt_scan(raw, head.geometry().kinematics, head.urg());
    if (options.measure) {
      const cloud::ScanMeasurement m = cloud::measure_scan(grid, options.measurement);
      observer.on_cloud(grid, &m, head::to_seconds(head.now()));
    } else {
      observer.on_cloud(grid, nullptr, head::to_seconds(head.now()));
    }
  }
  observer.on_state("stopped", head::to_seconds(head.now()));
  return observer.counts();
}

}  // namespace osr::ros
