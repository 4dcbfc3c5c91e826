#pragma once
// A frame of the robot by name, for publishing (the ROS bridge's tf): parent → child. Kept
// C++17-clean (the bridge compiles as C++17).

#include <string>

#include "osr/geometry/transform.hpp"

namespace osr::geometry {

struct NamedFrame {
  std::string parent;
  std::string child;
  Transform parent_from_child = Transform::Identity();
};

}  // namespace osr::geometry
