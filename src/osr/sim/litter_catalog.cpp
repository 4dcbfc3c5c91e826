#include "osr/sim/litter_catalog.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace osr::sim {
namespace {

Eigen::Vector3f srgb(int r, int g, int b) {
  auto lin = [](int c) { return static_cast<float>(std::pow(c / 255.0, 2.2)); };
  return {lin(r), lin(g), lin(b)};
}

// The parameters from which a bottle's outline is built.
struct BottleShape {
  double length;          // m
  double radius;          // m, body
  double shoulder_z;      // m, where the body starts to narrow
  double neck_z;          // m, where the shoulder meets the neck
  double neck_radius;     // m
  double cap_height;      // m
  double cap_radius;      // m
  double shoulder_power;  // 1 conical, < 1 round (dome), > 1 concave
  double waist_depth;     // m, a grip waist in the middle of the body (0: none)
  double wave_depth;      // m, ripples of a squeezed bottle (0: none)
};

std::vector<Eigen::Vector2d> bottle_outline(const BottleShape& s) {
  std::vector<Eigen::Vector2d> p;
  const double base_r = 0.82 * s.radius;
  p.emplace_back(0.0, base_r);
  p.emplace_back(0.006, 0.97 * s.radius);
  p.emplace_back(0.014, s.radius);
  const int body_knots = 6;
  for (int i = 1; i <= body_knots; ++i) {
    const double z = 0.014 + (s.shoulder_z - 0.014) * i / body_knots;
    const double u = (z - 0.014) / (s.shoulder_z - 0.014);
    double r = s.radius - s.waist_depth * std::sin(std::numbers::pi * u);
    r -= s.wave_depth * (0.5 + 0.5 * std::cos(2.0 * std::numbers::pi * 3.0 * u));
    p.emplace_back(z, r);
  }
  const int shoulder_knots = 6;
  for (int i = 1; i <= shoulder_knots; ++i) {
    const double u = static_cast<double>(i) / shoulder_knots;
    const double z = s.shoulder_z + (s.neck_z - s.shoulder_z) * u;
    const double shape = std::pow(u, 1.0 / s.shoulder_power);
    p.emplace_back(z, s.radius + (s.neck_radius - s.radius) * shape);
  }
  const double cap_z0 = s.length - s.cap_height;
  p.emplace_back(cap_z0 - 0.004, s.neck_radius);
  p.emplace_back(cap_z0 - 0.003, s.neck_radius * 1.25);  // the neck ring
  p.emplace_back(cap_z0 - 0.001, s.neck_radius);
  p.emplace_back(cap_z0, s.cap_radius);
  p.emplace_back(s.length, s.cap_radius);
  return p;
}

std::vector<Eigen::Vector2d> can_outline(double length, double radius) {
  return {{0.0, 0.80 * radius},
          {0.010, radius},
          {length - 0.016, radius},
          {length - 0.004, 0.84 * radius},
          {length - 0.002, 0.86 * radius},
          {length, 0.86 * radius}};
}

LitterKind bottle(std::string name, const BottleShape& s, double label0, double label1,
                  double rings, Eigen::Vector3f body, float transparency, Eigen::Vector3f label,
                  Eigen::Vector3f print, Eigen::Vector3f cap) {
  LitterKind k;
  k.name = std::move(name);
  k.cls = LitterClass::kBottle;
  k.length = s.length;
  k.radius = s.radius;
  k.profile = bottle_outline(s);
  k.label_z0 = label0;
  k.label_z1 = label1;
  k.cap_z0 = s.length - s.cap_height;
  k.ring_pitch = rings;
  k.body_colour = body;
  k.transparency = transparency;
  k.label_colour = label;
  k.print_colour = print;
  k.cap_colour = cap;
  k.lrf_reflectivity = transparency > 0.5f ? 0.35f : 0.8f;
  return k;
}

std::vector<LitterKind> make_catalog() {
  std::vector<LitterKind> c;
  // Clear PET water and tea bottles with a band label, in the sizes the street sees most.
  c.push_back(bottle("pet500_water",
                     {0.205, 0.0325, 0.125, 0.178, 0.0125, 0.020, 0.0150, 0.7, 0, 0}, 0.060, 0.110,
                     0.0, srgb(225, 238, 245), 0.82f, srgb(30, 110, 200), srgb(240, 240, 250),
                     srgb(240, 240, 240)));
  c.push_back(bottle("pet500_tea", {0.210, 0.0330, 0.135, 0.183, 0.0125, 0.020, 0.0150, 0.5, 0, 0},
                     0.050, 0.125, 0.012, srgb(215, 235, 205), 0.78f, srgb(40, 140, 60),
                     srgb(240, 230, 180), srgb(30, 130, 50)));
  c.push_back(bottle("pet350_small",
                     {0.160, 0.0290, 0.095, 0.135, 0.0120, 0.018, 0.0145, 0.7, 0, 0}, 0.040, 0.085,
                     0.0, srgb(230, 235, 240), 0.82f, srgb(235, 120, 30), srgb(255, 240, 220),
                     srgb(240, 110, 20)));
  c.push_back(bottle(
      "pet2000_cola", {0.310, 0.0530, 0.180, 0.265, 0.0135, 0.022, 0.0160, 0.6, 0, 0}, 0.090, 0.165,
      0.0, srgb(70, 40, 30), 0.25f, srgb(200, 20, 30), srgb(250, 250, 250), srgb(200, 20, 25)));
  c.push_back(bottle("pet1500_water",
                     {0.300, 0.0450, 0.170, 0.255, 0.0135, 0.022, 0.0160, 0.9, 0, 0}, 0.120, 0.160,
                     0.011, srgb(210, 230, 250), 0.85f, srgb(245, 245, 250), srgb(230, 60, 140),
                     srgb(30, 90, 210)));
  c.push_back(bottle("pet600_sports",
                     {0.220, 0.0350, 0.150, 0.190, 0.0150, 0.022, 0.0180, 0.6, 0.004, 0}, 0.060,
                     0.140, 0.0, srgb(235, 235, 235), 0.75f, srgb(120, 125, 130),
                     srgb(240, 140, 20), srgb(245, 120, 25)));
  c.push_back(bottle("pet1000_oil",
                     {0.290, 0.0420, 0.200, 0.250, 0.0140, 0.024, 0.0170, 0.5, 0.003, 0}, 0.100,
                     0.180, 0.0, srgb(225, 170, 40), 0.35f, srgb(60, 150, 50), srgb(250, 210, 40),
                     srgb(250, 200, 30)));
  c.push_back(bottle("pet280_mini", {0.135, 0.0275, 0.080, 0.112, 0.0115, 0.018, 0.0140, 0.6, 0, 0},
                     0.030, 0.070, 0.0, srgb(230, 235, 240), 0.82f, srgb(240, 200, 30),
                     srgb(200, 30, 30), srgb(245, 245, 245)));
  c.push_back(bottle("pet500_soda", {0.215, 0.0340, 0.130, 0.185, 0.0125, 0.020, 0.0150, 0.8, 0, 0},
                     0.065, 0.120, 0.0, srgb(120, 200, 120), 0.70f, srgb(245, 245, 245),
                     srgb(30, 150, 60), srgb(20, 140, 60)));
  c.push_back(bottle(
      "pet900_juice", {0.240, 0.0400, 0.160, 0.205, 0.0160, 0.022, 0.0190, 0.6, 0, 0}, 0.070, 0.150,
      0.0, srgb(240, 140, 30), 0.30f, srgb(250, 250, 240), srgb(240, 120, 20), srgb(240, 130, 20)));
  c.push_back(bottle("hdpe500_milk",
                     {0.190, 0.0340, 0.120, 0.165, 0.0160, 0.020, 0.0180, 0.45, 0, 0}, 0.050, 0.105,
                     0.0, srgb(238, 238, 232), 0.0f, srgb(238, 238, 232), srgb(30, 80, 190),
                     srgb(30, 80, 190)));
  c.push_back(bottle("pet1500_squeezed",
                     {0.280, 0.0440, 0.175, 0.240, 0.0135, 0.022, 0.0160, 0.8, 0, 0.004}, 0.0, 0.0,
                     0.0, srgb(220, 235, 245), 0.85f, srgb(255, 255, 255), srgb(0, 0, 0),
                     srgb(30, 100, 200)));
  LitterKind al;
  al.name = "can350_aluminium";
  al.cls = LitterClass::kCan;
  al.length = 0.122;
  al.radius = 0.033;
  al.profile = can_outline(al.length, al.radius);
  al.label_z0 = 0.012;
  al.label_z1 = 0.104;
  al.cap_z0 = al.length - 0.016;
  al.body_colour = srgb(200, 200, 205);
  al.label_colour = srgb(190, 20, 30);
  al.print_colour = srgb(240, 240, 240);
  al.cap_colour = srgb(205, 205, 210);
  al.metallic = true;
  al.lrf_reflectivity = 1.0f;
  c.push_back(al);
  LitterKind st = al;
  st.name = "can500_steel";
  st.length = 0.168;
  st.profile = can_outline(st.length, st.radius);
  st.label_z1 = 0.150;
  st.cap_z0 = st.length - 0.016;
  st.body_colour = srgb(170, 172, 178);
  st.label_colour = srgb(20, 60, 160);
  st.print_colour = srgb(250, 210, 40);
  st.cap_colour = srgb(175, 178, 182);
  c.push_back(st);
  return c;
}

}  // namespace

const char* to_string(LitterClass c) { return c == LitterClass::kBottle ? "bottle" : "can"; }

const std::vector<LitterKind>& litter_catalog() {
  static const std::vector<LitterKind> catalog = make_catalog();
  return catalog;
}

double profile_radius(const LitterKind& kind, double z) {
  const auto& p = kind.profile;
  if (z < p.front().x() || z > p.back().x()) return 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    if (z <= p[i].x()) {
      const double dz = p[i].x() - p[i - 1].x();
      if (dz <= 0) return std::max(p[i].y(), p[i - 1].y());
      const double u = (z - p[i - 1].x()) / dz;
      return p[i - 1].y() + u * (p[i].y() - p[i - 1].y());
    }
  }
  return p.back().y();
}

}  // namespace osr::sim
