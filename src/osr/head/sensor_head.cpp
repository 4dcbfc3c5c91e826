#include "osr/head/sensor_head.hpp"

#include <cmath>

#include "osr/core/error.hpp"

namespace osr::head {

std::string TiltSweep::validate() const {
  if (lines < 2) return "a tilt sweep needs at least 2 lines";
  if (!std::isfinite(beta_start) || !std::isfinite(beta_end)) return "tilt angles must be finite";
  if (beta_start == beta_end) return "beta_start and beta_end must differ";
  return {};
}

lrf::RawTiltScan tilt_scan(SensorHead& head, const TiltSweep& sweep,
                           const std::function<void(int line)>& after_line) {
  require_valid(sweep, "tilt_scan");
  const geometry::MotorAngles start = head.angles();
  lrf::RawTiltScan raw;
  raw.first_step = head.urg().first_step;
  raw.last_step = head.urg().last_step;
  raw.lines.reserve(static_cast<std::size_t>(sweep.lines));
  for (int j = 0; j < sweep.lines; ++j) {
    geometry::MotorAngles target = start;
    target.beta = sweep.beta_start + (sweep.beta_end - sweep.beta_start) * j / (sweep.lines - 1);
    if (!head.move_to(target))
      throw InvalidOptions("tilt_scan: the sweep leaves the tilt motor's limits at line " +
                           std::to_string(j));
    raw.lines.push_back(head.scan());
    if (after_line) after_line(j);
  }
  return raw;
}

}  // namespace osr::head
