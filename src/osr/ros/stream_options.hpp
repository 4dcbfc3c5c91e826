#pragma once
// What `osr ros` and `osr record` stream from a head, and what they count (head_stream.hpp
// runs it). No ROS header here: the bridge's public headers are included by C++20 code, and
// ROS 1's message headers compile only as C++17 (see CMakeLists.txt).

#include <string>
#include <vector>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/geometry/named_frame.hpp"
#include "osr/head/sensor_head.hpp"

namespace osr::ros {

// Cycles of: a stereo pair at the standard pose, then a stepped tilt sweep with a stereo pair
// after every few lines, the sweep assembled into a point grid in Σr and measured.
struct StreamOptions {
  head::TiltSweep sweep{0.0, 0.6981317, 40};  // β 0°…40° in 40 lines
  int frame_every_lines = 2;                  // a stereo pair after every this many lines
  bool measure = true;                        // measure each cloud (markers)
  cloud::ScanMeasurementOptions measurement;
  double duration_s =
      10.0;  // head time to stream (whole sweeps, so at least); 0: until told to stop
  // The robot's own frames (robot/body_frames.hpp: its hands and hand-eye cameras), added to
  // every tf message; fixed, as the arms stand still while the head streams alone.
  std::vector<geometry::NamedFrame> robot_frames;
  std::string validate() const;
};

struct StreamCounts {
  int scans = 0;       // LaserScan messages
  int frames = 0;      // stereo pairs (two Images + two CameraInfos each)
  int clouds = 0;      // PointCloud2 messages
  int transforms = 0;  // TFMessages
};

}  // namespace osr::ros
