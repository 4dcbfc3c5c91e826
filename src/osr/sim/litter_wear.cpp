#include "osr/sim/litter_wear.hpp"

#include <cmath>
#include <numbers>

namespace osr::sim {

LitterWear draw_litter_wear(bool is_can, bool standing, const Eigen::Vector3d& up_local,
                            std::mt19937_64& rng) {
  const auto uniform = [](std::mt19937_64& g, double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(g);
  };
  LitterWear w;
  w.pattern = static_cast<std::uint32_t>(rng());
  // Crushed: trodden-on bottles keep ~45–90 % of their width, cans ~35–80 %; a standing one
  // was squeezed by hand, less.
  if (uniform(rng, 0, 1) < (is_can ? 0.6 : 0.5)) {
    w.crush =
        standing ? uniform(rng, 0.7, 0.95) : uniform(rng, is_can ? 0.35 : 0.45, is_can ? 0.8 : 0.9);
    const Eigen::Vector2d up(up_local.x(), up_local.y());
    const double a = uniform(rng, 0, 2 * std::numbers::pi);
    // Lying: squashed along the local direction that points up (it lies flat after).
    w.crush_direction = !standing && up.norm() > 1e-6 ? Eigen::Vector2d(up.normalized())
                                                      : Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  w.dents = static_cast<float>(uniform(rng, 0, 1) < 0.7 ? uniform(rng, 0.2, 0.8) : 0.0);
  w.label_left = static_cast<float>(uniform(rng, 0, 1) < 0.4 ? uniform(rng, 0.0, 0.8) : 1.0);
  w.cap_off = !is_can && uniform(rng, 0, 1) < 0.3;
  w.dirt = static_cast<float>(uniform(rng, 0, 1) < 0.6 ? uniform(rng, 0.1, 0.6) : 0.0);
  return w;
}

}  // namespace osr::sim
