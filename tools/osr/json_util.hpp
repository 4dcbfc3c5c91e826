#pragma once
// Small helpers to put Eigen values into nlohmann::json reports.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "osr/geometry/pinhole_camera.hpp"

namespace osr::tools {

inline nlohmann::json to_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// [u, v] or null.
inline nlohmann::json pixel_json(const geometry::Projection& p) {
  if (!p.ok()) return nullptr;
  return {p.pixel.x(), p.pixel.y()};
}

}  // namespace osr::tools
