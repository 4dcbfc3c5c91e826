#pragma once
// `osr run`'s loop on any SensorHead, until the pipeline lands (it will replace this one
// function): grab stereo frames, hand each to a detector, and between frames run tilt sweeps.
// A HardwareFault ends the run cleanly: the sweep it interrupted is dropped whole (never
// counted or handed on half), the fault is reported, the motors are left where they stopped.

#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/head/hardware_fault.hpp"
#include "osr/head/sensor_head.hpp"

namespace osr::head {

struct RunDetection {
  int frame = 0;   // index of the stereo frame
  cv::Rect2d box;  // in the left image, pixels
};

struct HeadRunOptions {
  double max_seconds = 5.0;   // s on the head's clock; the run also ends at the input's end
  int max_frames = 0;         // 0 = no limit
  int frames_per_sweep = 10;  // a tilt sweep after every N frames (0 = no sweeps)
  TiltSweep sweep{0.0, 0.6981317, 20};
  std::string validate() const;
};

struct HeadRunReport {
  int frames = 0;
  int scans = 0;       // LRF scans of the whole sweeps
  int tilt_scans = 0;  // whole sweeps
  std::vector<FaultReport> faults;
  std::vector<RunDetection> detections;
  std::string stopped_by;  // "max_seconds", "max_frames", "end of input", or the fault
};

using FrameDetector = std::function<std::vector<RunDetection>(const StereoFrame&, int frame)>;
// Called with each whole sweep (a writer, the scan measurement).
using SweepHandler = std::function<void(const lrf::RawTiltScan&)>;

HeadRunReport run_head(SensorHead& head, const HeadRunOptions& options,
                       const FrameDetector& detect = {}, const SweepHandler& on_sweep = {});

}  // namespace osr::head
