#pragma once
// The one seam between the pipeline and a sensor head (DESIGN.md): hardware, the simulation
// (sim::SimulatedHead) and recorded data all implement SensorHead, so the pipeline never knows
// which it drives. Kept small on purpose: grab a stereo frame, take one LRF scan, move the
// motors and read their angles, and read or let pass the head's clock.

#include <chrono>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "osr/core/urg_parameters.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/lrf/raw_tilt_scan.hpp"

namespace osr::head {

// Time on the head's clock, since the head was opened. Simulated heads run it faster than real
// time and deterministically; hardware uses the host's steady clock.
using Duration = std::chrono::nanoseconds;

// Seconds of a Duration, for the places (RawScanLine::time_s) that store a double.
inline double to_seconds(Duration d) { return std::chrono::duration<double>(d).count(); }

struct StereoFrame {
  cv::Mat left;                  // CV_8UC3 BGR, the left camera's image (M×N of its intrinsics)
  cv::Mat right;                 // CV_8UC3 BGR, the right camera's image
  Duration time{0};              // exposure time on the head's clock
  geometry::MotorAngles angles;  // head angles during the exposure, rad
};

class SensorHead {
 public:
  virtual ~SensorHead() = default;

  // The head's fixed geometry (motors, LRF mount, cameras) and its LRF's parameters.
  virtual const geometry::HeadGeometry& geometry() const = 0;
  virtual const UrgParameters& urg() const = 0;

  // The head's clock, and letting time pass on it (a simulation advances its clock; hardware
  // sleeps).
  virtual Duration now() const = 0;
  virtual void wait(Duration duration) = 0;

  // The motor angles as counted from the pulses sent (there are no encoders).
  virtual geometry::MotorAngles angles() const = 0;
  // Drives the three motors to the pulse counts nearest `target` and returns when they stand
  // still, with the time the move took; nullopt (and no motion) when `target` lies outside a
  // motor's limits.
  virtual std::optional<Duration> move_to(const geometry::MotorAngles& target) = 0;

  // Grabs one frame from both cameras at the current angles.
  virtual StereoFrame grab_stereo() = 0;
  // Takes one LRF scan (steps first_step..last_step of urg()) at the current angles; takes one
  // scan period of head time.
  virtual lrf::RawScanLine scan() = 0;
};

// A stepped tilt sweep (ALGORITHMS.md §5.4.1): β from beta_start to beta_end in `lines` equal
// steps, one scan per step with the head standing still.
struct TiltSweep {
  double beta_start = 0.0;       // rad, tilt of the first line (positive = nose down)
  double beta_end = 0.6981317;   // rad, tilt of the last line (40°)
  int lines = 100;               // J: scans in the sweep (≥ 2)
  std::string validate() const;  // empty when valid
};

// Runs `sweep` on `head` at its current pan and roll and returns the raw scans in time order,
// with the β of each line. Throws osr::InvalidOptions when the sweep is invalid or leaves the
// tilt motor's limits. `after_line(j)`, when given, runs right after line j is scanned (a
// simulator keeps that line's truth there).
lrf::RawTiltScan tilt_scan(SensorHead& head, const TiltSweep& sweep,
                           const std::function<void(int line)>& after_line = {});

}  // namespace osr::head
