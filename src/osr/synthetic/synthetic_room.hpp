#pragma once
// A fixed synthetic room for the URG emulator until the simulator's LRF model plugs in: the
// scan plane of an LRF standing in a rectangular room with boxes and cylinders, ray-cast in
// 2-D, with URG-04LX-like noise and error codes.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "osr/urg_emulator/range_source.hpp"

namespace osr::synthetic {

struct SyntheticRoomOptions {
  std::uint64_t seed = 1;        // scene 1 is the default layout; others are random layouts
  double noise_sigma_m = 0.010;  // m, range noise below 1 m (URG-04LX: ±10 mm)
  double noise_fraction = 0.01;  // beyond 1 m the noise σ is this fraction of the range
  double dropout_rate = 0.01;    // probability of error code 6 ("other") on a return
  double grazing_cos = 0.15;     // |cos incidence| below this gives error code 7 half the time
  std::string validate() const;
};

struct Box {  // axis-aligned rectangle in the scan plane, metres
  Eigen::Vector2d min, max;
};
struct Cylinder {  // a circle in the scan plane, metres
  Eigen::Vector2d centre;
  double radius;
};

class SyntheticRoom final : public urg_emulator::RangeSource {
 public:
  explicit SyntheticRoom(SyntheticRoomOptions options = {});
  void measure(const UrgParameters& urg, std::uint64_t scan_index, double time_s,
               std::vector<std::uint16_t>& out) override;
  // The noise-free distance (m) along the beam at angle `theta` (rad, Σl) and the cosine of
  // its incidence; infinity when nothing is hit.
  double true_range(double theta, double* incidence_cos = nullptr) const;

  const std::vector<Box>& boxes() const { return boxes_; }
  const std::vector<Cylinder>& cylinders() const { return cylinders_; }

 private:
  SyntheticRoomOptions options_;
  Box room_;  // walls: the inside of this rectangle (the LRF stands at the origin)
  std::vector<Box> boxes_;
  std::vector<Cylinder> cylinders_;
};

}  // namespace osr::synthetic
