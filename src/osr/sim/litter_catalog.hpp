#pragma once
// The litter the simulated street holds: 12 kinds of plastic bottle and 2 kinds of can, each a
// surface of revolution about its own axis with a body, shoulder, neck and cap (chapter §3.1.1
// trains on "12 kinds of plastic bottles"). Sizes are those of common drink containers.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace osr::sim {

enum class LitterClass { kBottle, kCan };

// "bottle" or "can".
const char* to_string(LitterClass c);

struct LitterKind {
  std::string name;  // e.g. "pet500_water"
  LitterClass cls = LitterClass::kBottle;
  double length = 0.2;    // m, base to cap top along the axis
  double radius = 0.033;  // m, largest body radius
  // Outline (z along the axis from the base, r the radius), both m, z non-decreasing; the
  // surface is the piecewise-conical surface through these knots, closed by discs at both ends.
  std::vector<Eigen::Vector2d> profile;
  double label_z0 = 0.0, label_z1 = 0.0;  // m, the label band along the axis (empty if equal)
  double cap_z0 = 0.0;                    // m, where the cap starts (to the top)
  double ring_pitch = 0.0;                // m, spacing of moulded rings on the body (0: none)
  Eigen::Vector3f body_colour{1, 1, 1};   // linear RGB tint of the body (or can print base)
  float transparency = 0.0f;              // 0 opaque … 1 clear; PET bodies ≈ 0.7–0.85
  Eigen::Vector3f label_colour{1, 1, 1};  // linear RGB
  Eigen::Vector3f print_colour{0, 0, 0};  // linear RGB of the stripes/text printed on the label
  Eigen::Vector3f cap_colour{1, 1, 1};    // linear RGB
  bool metallic = false;                  // cans: specular metal
  float lrf_reflectivity = 0.9f;          // 0…1, relative return strength for the URG
};

// The 12 bottle kinds (index = kind number 0…11) followed by the cans (12 aluminium, 13 steel).
const std::vector<LitterKind>& litter_catalog();
inline constexpr int kBottleKinds = 12;
inline constexpr int kCanKinds = 2;

// Radius of `kind`'s surface at axial position z (m), 0 outside [0, length].
double profile_radius(const LitterKind& kind, double z);

}  // namespace osr::sim
