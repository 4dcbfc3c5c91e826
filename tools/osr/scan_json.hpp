#pragma once
// The JSON of a scan measurement (issue 6's shape), shared by `osr scan` and `osr eval scan`.

#include <nlohmann/json.hpp>

#include "osr/cloud/scan_measurement.hpp"

namespace osr::tools {

inline nlohmann::json scan_json(const cloud::ScanMeasurement& m, double ms) {
  nlohmann::json planes = nlohmann::json::array(), objects = nlohmann::json::array();
  for (std::size_t p = 0; p < m.planes.planes.size(); ++p) {
    const auto& plane = m.planes.planes[p];
    planes.push_back({{"normal", {plane.normal.x(), plane.normal.y(), plane.normal.z()}},
                      {"offset", plane.offset},
                      {"inliers", plane.inliers.size()},
                      {"rms", plane.rms},
                      {"floor", static_cast<int>(p) == m.floor}});
  }
  for (const auto& o : m.objects) {
    const auto& b = o.posture;
    objects.push_back({{"center", {b.center.x(), b.center.y(), b.center.z()}},
                       {"axis", {b.axis.x(), b.axis.y(), b.axis.z()}},
                       {"length", b.length},
                       {"radius", b.radius},
                       {"pose", b.standing ? "standing" : "lying"},
                       {"yaw", b.standing ? nlohmann::json(nullptr) : nlohmann::json(b.yaw)},
                       {"points", b.points},
                       {"rms", b.rms}});
  }
  return {{"planes", planes}, {"objects", objects}, {"ms", ms}};
}

}  // namespace osr::tools
