#include "osr/vision/track_loss.hpp"

#include <algorithm>
#include <cmath>

namespace osr::vision {

const char* to_string(LossReason r) {
  switch (r) {
    case LossReason::kNone:
      return "none";
    case LossReason::kLowMass:
      return "low_mass";
    case LossReason::kLowProbability:
      return "low_probability";
    case LossReason::kCollapsed:
      return "collapsed";
    case LossReason::kExploded:
      return "exploded";
    case LossReason::kJumped:
      return "jumped";
    case LossReason::kAtBorder:
      return "at_border";
    case LossReason::kDetectorDisagrees:
      return "detector_disagrees";
  }
  return "none";
}

std::string LossOptions::validate() const {
  if (!(min_mass_px >= 0)) return "min_mass_px must be >= 0";
  if (!(min_mass_fraction >= 0 && min_mass_fraction < 1))
    return "min_mass_fraction must lie in [0, 1)";
  if (!(min_mean_probability >= 0 && min_mean_probability < 1))
    return "min_mean_probability must lie in [0, 1)";
  if (!(min_mean_fraction >= 0 && min_mean_fraction < 1))
    return "min_mean_fraction must lie in [0, 1)";
  if (min_side_px < 1) return "min_side_px must be >= 1";
  if (!(max_growth > 1)) return "max_growth must be > 1";
  if (!(max_jump_px >= 0)) return "max_jump_px must be >= 0";
  if (!(max_jump_sizes >= 0)) return "max_jump_sizes must be >= 0";
  if (max_border_frames < 0) return "max_border_frames must be >= 0";
  if (!(border_fraction >= 0 && border_fraction <= 0.5))
    return "border_fraction must lie in [0, 0.5]";
  return {};
}

LossReason check_loss(const TrackEvidence& e, const LossOptions& o) {
  if (e.mass_px < std::max(o.min_mass_px, o.min_mass_fraction * e.initial_mass_px))
    return LossReason::kLowMass;
  if (e.mean_probability <
      std::max(o.min_mean_probability, o.min_mean_fraction * e.initial_mean_probability))
    return LossReason::kLowProbability;
  if (std::min(e.window.width, e.window.height) < o.min_side_px) return LossReason::kCollapsed;
  if (e.window.area() > o.max_growth * e.initial_area_px) return LossReason::kExploded;
  const double plausible =
      o.max_jump_px + o.max_jump_sizes * std::max(e.window.width, e.window.height);
  if (std::hypot(e.shift.x, e.shift.y) > plausible) return LossReason::kJumped;
  if (e.border_frames > o.max_border_frames) return LossReason::kAtBorder;
  return LossReason::kNone;
}

}  // namespace osr::vision
