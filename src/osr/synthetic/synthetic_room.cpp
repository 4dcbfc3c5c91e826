#include "osr/synthetic/synthetic_room.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "osr/core/error.hpp"

namespace osr::synthetic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance along unit ray d from the origin to the boundary of box b (entering from outside
// when `inside` is false, leaving it when true); the hit's normal in *n.
double ray_box(const Eigen::Vector2d& d, const Box& b, bool inside, Eigen::Vector2d* n) {
  double best = kInf;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) continue;
    for (const double plane : {b.min[axis], b.max[axis]}) {
      const double t = plane / d[axis];
      if (t <= 1e-9 || t >= best) continue;
      const double other = t * d[1 - axis];
      if (other < b.min[1 - axis] - 1e-12 || other > b.max[1 - axis] + 1e-12) continue;
      // Entering from outside hits only faces turned towards the origin.
      const bool facing = (plane == b.min[axis]) ? d[axis] > 0 : d[axis] < 0;
      if (!inside && !facing) continue;
      best = t;
      *n = Eigen::Vector2d::Zero();
      (*n)[axis] = 1.0;
    }
  }
  return best;
}

double ray_circle(const Eigen::Vector2d& d, const Cylinder& c, Eigen::Vector2d* n) {
  const double b = d.dot(c.centre);
  const double disc = b * b - (c.centre.squaredNorm() - c.radius * c.radius);
  if (disc < 0) return kInf;
  const double t = b - std::sqrt(disc);
  if (t <= 1e-9) return kInf;
  *n = (t * d - c.centre).normalized();
  return t;
}

}  // namespace

std::string SyntheticRoomOptions::validate() const {
  if (!(noise_sigma_m >= 0) || !(noise_fraction >= 0)) return "noise must be >= 0";
  if (!(dropout_rate >= 0 && dropout_rate <= 1)) return "dropout_rate must be in [0, 1]";
  if (!(grazing_cos >= 0 && grazing_cos < 1)) return "grazing_cos must be in [0, 1)";
  return {};
}

SyntheticRoom::SyntheticRoom(SyntheticRoomOptions options) : options_(options) {
  require_valid(options_, "SyntheticRoom");
  if (options_.seed == 1) {
    // A 7 m × 5 m room, the LRF 1.5 m from the back wall: two boxes and three cylinders in
    // front and to the sides, one far corner beyond DMAX (5.6 m).
    room_ = {{-1.5, -2.5}, {5.5, 2.5}};
    boxes_ = {{{1.2, -1.4}, {1.8, -0.8}}, {{3.0, 0.6}, {3.6, 1.5}}};
    cylinders_ = {{{2.0, 0.3}, 0.15}, {{0.8, 1.2}, 0.10}, {{-0.6, -1.2}, 0.20}};
  } else {
    std::mt19937_64 rng(options_.seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    room_ = {{-1.0 - 2.0 * u(rng), -1.5 - 2.0 * u(rng)}, {3.0 + 3.0 * u(rng), 1.5 + 2.0 * u(rng)}};
    auto inside = [&](double margin) {
      Eigen::Vector2d p;
      do {
        p = {room_.min.x() + margin + u(rng) * (room_.max.x() - room_.min.x() - 2 * margin),
             room_.min.y() + margin + u(rng) * (room_.max.y() - room_.min.y() - 2 * margin)};
      } while (p.norm() < 0.6);  // keep the LRF clear
      return p;
    };
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d c = inside(0.6);
      const Eigen::Vector2d h(0.1 + 0.3 * u(rng), 0.1 + 0.3 * u(rng));
      if ((c.cwiseAbs() - h).maxCoeff() > 0.2) boxes_.push_back({c - h, c + h});
    }
    for (int k = 0; k < 3; ++k) cylinders_.push_back({inside(0.4), 0.05 + 0.2 * u(rng)});
  }
}

double SyntheticRoom::true_range(double theta, double* incidence_cos) const {
  const Eigen::Vector2d d(std::cos(theta), std::sin(theta));
  Eigen::Vector2d n, best_n = Eigen::Vector2d::UnitX();
  double best = ray_box(d, room_, true, &n);
  if (best < kInf) best_n = n;
  for (const Box& b : boxes_) {
    const double t = ray_box(d, b, false, &n);
    if (t < best) best = t, best_n = n;
  }
  for (const Cylinder& c : cylinders_) {
    const double t = ray_circle(d, c, &n);
    if (t < best) best = t, best_n = n;
  }
  if (incidence_cos) *incidence_cos = std::abs(d.dot(best_n));
  return best;
}

void SyntheticRoom::measure(const UrgParameters& urg, std::uint64_t scan_index, double /*time_s*/,
                            std::vector<std::uint16_t>& out) {
  out.assign(urg_emulator::kLastStep + 1, 0);
  std::mt19937_64 rng(options_.seed * 0x9E3779B97F4A7C15ULL + scan_index);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s <= urg_emulator::kLastStep; ++s) {
    if (s < urg.first_step || s > urg.last_step) {
      out[static_cast<std::size_t>(s)] = 19;  // behind the housing: "step cannot be measured" [INF]
      continue;
    }
    double cos_in = 1.0;
    const double r = true_range(urg.step_angle(s), &cos_in);
    const double noisy =
        r + gauss(rng) * (r < 1.0 ? options_.noise_sigma_m : options_.noise_fraction * r);
    std::uint16_t v;
    if (!(r < kInf) || noisy * 1000.0 > urg.max_range_mm)
      v = 0;  // nothing within DMAX ("possibly at 22 m")
    else if (cos_in < options_.grazing_cos && u(rng) < 0.5)
      v = 7;
    else if (u(rng) < options_.dropout_rate)
      v = 6;
    else
      v = static_cast<std::uint16_t>(std::max<long>(urg.min_range_mm, std::lround(noisy * 1000.0)));
    out[static_cast<std::size_t>(s)] = v;
  }
}

}  // namespace osr::synthetic
