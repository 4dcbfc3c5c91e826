#pragma once
// How a piece of litter has been used and thrown away: the real photos' bottles are crushed,
// dented, dirty, with labels torn and caps lost; the catalogue's kinds are new. A LitterWear
// changes one object's shape (an elliptic cross-section, the cap gone) and its look (dents in
// the shading, part of the label, dirt); `plain()` wear changes nothing.

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace osr::sim {

struct LitterWear {
  // The cross-section is squashed to `crush` of its width along `crush_direction` (the
  // object's local frame, unit, in the xy plane): 1 = round.
  double crush = 1.0;
  Eigen::Vector2d crush_direction = Eigen::Vector2d::UnitX();
  bool cap_off = false;       // the cap is gone (the neck is open)
  float dents = 0.0f;         // 0 … 1, strength of the dents' tilt of the surface normal
  float label_left = 1.0f;    // share of the label's circumference still there (1 = whole)
  float dirt = 0.0f;          // 0 … 1, how much of the surface is smeared with dirt
  std::uint32_t pattern = 0;  // seeds the dents', tears' and dirt's patterns

  bool plain() const {
    return crush == 1.0 && !cap_off && dents == 0 && label_left == 1 && dirt == 0;
  }

  // A point of the round (catalogue) shape, local frame → the worn shape, and back.
  Eigen::Vector3d squash(const Eigen::Vector3d& round) const { return stretch(round, crush); }
  Eigen::Vector3d unsquash(const Eigen::Vector3d& worn) const { return stretch(worn, 1 / crush); }
  // The worn surface's normal from the round shape's normal at the matching point (unit).
  Eigen::Vector3d worn_normal(const Eigen::Vector3d& round_normal) const {
    return stretch(round_normal, 1 / crush).normalized();
  }

 private:
  Eigen::Vector3d stretch(const Eigen::Vector3d& p, double f) const {
    const double along = crush_direction.x() * p.x() + crush_direction.y() * p.y();
    const double k = (f - 1) * along;
    return {p.x() + k * crush_direction.x(), p.y() + k * crush_direction.y(), p.z()};
  }
};

// Wear drawn at random: crushed (cans more often, and harder), dents, a torn label, a lost cap
// (bottles), dirt. `up_local` is the world's up in the object's frame: a lying object is
// crushed from above (it lies flat), a standing one from the side.
LitterWear draw_litter_wear(bool is_can, bool standing, const Eigen::Vector3d& up_local,
                            std::mt19937_64& rng);

}  // namespace osr::sim
