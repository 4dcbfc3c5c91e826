#include "osr/core/urg_parameters.hpp"

#include <cmath>
#include <numbers>

namespace osr {

double UrgParameters::step_angle(double step) const {
  return (step - front_step) * 2.0 * std::numbers::pi / angular_resolution;
}

double UrgParameters::scan_period_s() const { return 60.0 / scan_rpm; }

int UrgParameters::forward_half_width(double field_deg) const {
  return static_cast<int>(std::lround(field_deg / 2.0 / 360.0 * angular_resolution));
}

Eigen::Vector3d UrgParameters::point(int step, double range_m) const {
  const double a = step_angle(step);
  return {range_m * std::cos(a), range_m * std::sin(a), 0.0};
}

std::string UrgParameters::validate() const {
  if (angular_resolution <= 0) return "ARES must be > 0";
  if (!(first_step <= front_step && front_step <= last_step)) return "need AMIN <= AFRT <= AMAX";
  if (first_step < 0 || last_step >= angular_resolution) return "steps must lie in [0, ARES)";
  if (min_range_mm <= 0 || max_range_mm <= min_range_mm) return "need 0 < DMIN < DMAX";
  if (scan_rpm <= 0) return "SCAN must be > 0";
  return {};
}

}  // namespace osr
