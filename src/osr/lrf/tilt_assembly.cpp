#include "osr/lrf/tilt_assembly.hpp"

#include <cmath>

#include "osr/core/error.hpp"

namespace osr::lrf {

namespace {

// Σr point of range r (m) on fractional step `step` at head angles a (Eq. 4).
Eigen::Vector3f robot_point(const geometry::HeadKinematics& head, const UrgParameters& urg,
                            const geometry::MotorAngles& a, double step, double range_m) {
  const double theta = urg.step_angle(step);
  const Eigen::Vector3d p_lrf(range_m * std::cos(theta), range_m * std::sin(theta), 0.0);
  return (head.robot_from_lrf(a) * p_lrf).cast<float>();
}

}  // namespace

PointGrid assemble_tilt_scan(const RawTiltScan& raw, const geometry::HeadKinematics& head,
                             const UrgParameters& urg) {
  require_valid(head, "assemble_tilt_scan");
  require_valid(urg, "assemble_tilt_scan");
  const int width = raw.steps();
  PointGrid grid(width, static_cast<int>(raw.lines.size()));
  for (int j = 0; j < grid.height; ++j) {
    const RawScanLine& line = raw.lines[static_cast<std::size_t>(j)];
    if (static_cast<int>(line.ranges_mm.size()) != width) continue;
    const bool moving = line.tilt_start != line.tilt_end;
    geometry::Transform robot_from_lrf =
        head.robot_from_lrf({line.pan, line.tilt_start, line.roll});
    for (int i = 0; i < width; ++i) {
      const int r = line.ranges_mm[static_cast<std::size_t>(i)];
      if (r < urg.min_range_mm || r > urg.max_range_mm) continue;
      const int step = raw.first_step + i;
      if (moving)
        robot_from_lrf = head.robot_from_lrf({line.pan, raw.tilt_at(line, step), line.roll});
      const Eigen::Vector3d p_lrf = urg.point(step, r * 1e-3);
      grid.at(i, j) = (robot_from_lrf * p_lrf).cast<float>();
    }
  }
  return grid;
}

PointGrid assemble_tilt_scan(const std::vector<Scan>& scans, const std::vector<ScanPose>& poses,
                             const geometry::HeadKinematics& head, const UrgParameters& urg) {
  require_valid(head, "assemble_tilt_scan");
  require_valid(urg, "assemble_tilt_scan");
  OSR_CHECK(scans.size() == poses.size(), "assemble_tilt_scan: one pose per scan needed");
  if (scans.empty()) return PointGrid(0, 0);
  const int width = static_cast<int>(scans[0].size());
  PointGrid grid(width, static_cast<int>(scans.size()));
  for (int j = 0; j < grid.height; ++j) {
    const Scan& scan = scans[static_cast<std::size_t>(j)];
    const ScanPose& pose = poses[static_cast<std::size_t>(j)];
    if (static_cast<int>(scan.size()) != width) continue;
    const bool per_value = !pose.tilt_per_value.empty();
    OSR_CHECK(!per_value || pose.tilt_per_value.size() == scan.size(),
              "assemble_tilt_scan: tilt_per_value must hold one β per value");
    for (int i = 0; i < width; ++i) {
      const double r = scan.range_m(static_cast<std::size_t>(i));
      if (std::isnan(r)) continue;
      const double t = width > 1 ? static_cast<double>(i) / (width - 1) : 0.0;
      const double beta = per_value ? pose.tilt_per_value[static_cast<std::size_t>(i)]
                                    : pose.tilt_start + t * (pose.tilt_end - pose.tilt_start);
      const double step = scan.step(static_cast<std::size_t>(i)) + 0.5 * (scan.cluster - 1);
      grid.at(i, j) = robot_point(head, urg, {pose.pan, beta, pose.roll}, step, r);
    }
  }
  return grid;
}

}  // namespace osr::lrf
