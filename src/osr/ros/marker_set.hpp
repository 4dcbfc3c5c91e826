#pragma once
// What /osr/markers shows, without ROS types (ros_messages.hpp turns it into a MarkerArray):
// measured bottles as cylinders, and points — a detection's or the pursued target's ground
// point — as spheres, each with a text label. No ROS header: the pipeline's publisher
// (tools/osr, C++20) fills it.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "osr/cloud/bottle_posture.hpp"

namespace osr::ros {

struct MarkedBottle {
  cloud::BottlePosture posture;  // Σr
  std::string label;
};

struct MarkedPoint {
  enum class Kind { kDetection, kTarget };
  Kind kind = Kind::kDetection;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // Σr
  std::string label;
};

struct MarkerSet {
  std::vector<MarkedBottle> bottles;
  std::vector<MarkedPoint> points;
};

}  // namespace osr::ros
