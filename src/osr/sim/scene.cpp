#include "osr/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "osr/core/error.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/sim/pedestrian_avoidance.hpp"

namespace osr::sim {
namespace {

constexpr int kPedestrianParts = 6;  // two legs, torso, head, two arms

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

Eigen::Vector3f srgb(double r, double g, double b) {
  auto lin = [](double c) { return static_cast<float>(std::pow(c / 255.0, 2.2)); };
  return {lin(r), lin(g), lin(b)};
}

// A rotation whose third column is `z` (unit).
Eigen::Matrix3d frame_with_z(const Eigen::Vector3d& z) {
  const Eigen::Vector3d helper =
      std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

Primitive make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw,
                   Surface surface, std::uint32_t label, const Eigen::Vector3f& colour) {
  Primitive p;
  p.shape = Shape::kBox;
  p.surface = surface;
  p.world_from_local_rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.world_from_local_translation = centre;
  p.size = half;
  p.label = label;
  p.colour = colour;
  p.update_bound();
  return p;
}

void set_capsule(Primitive& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  p.shape = Shape::kCapsule;
  const Eigen::Vector3d d = b - a;
  p.world_from_local_rotation = frame_with_z(d.normalized());
  p.world_from_local_translation = 0.5 * (a + b);
  p.size = {r, 0.5 * d.norm(), 0.0};
  p.update_bound();
}

void pose_pedestrian(const Pedestrian& ped, double t, Primitive* parts) {
  int dir = 1;
  const Eigen::Vector2d xy = ped.position(t, &dir);
  const double h = ped.height;
  const Eigen::Vector3d fwd(0.0, dir, 0.0);
  const Eigen::Vector3d side(1.0, 0.0, 0.0);
  const Eigen::Vector3d base(xy.x(), xy.y(), 0.0);
  const double phase = 2.0 * std::numbers::pi * std::abs(ped.speed * t) / 1.4;
  const double swing = 0.20 * std::sin(phase);
  const double hip_z = 0.52 * h, shoulder_z = 0.81 * h;
  for (int leg = 0; leg < 2; ++leg) {
    const double s = leg == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d hip = base + s * 0.09 * side + Eigen::Vector3d(0, 0, hip_z);
    const Eigen::Vector3d foot =
        base + s * 0.10 * side + s * swing * fwd + Eigen::Vector3d(0, 0, 0.06);
    set_capsule(parts[leg], foot, hip, 0.065);
    const Eigen::Vector3d shoulder =
        base + s * 0.22 * side + Eigen::Vector3d(0, 0, shoulder_z - 0.03);
    const Eigen::Vector3d hand =
        base + s * 0.25 * side - s * 0.8 * swing * fwd + Eigen::Vector3d(0, 0, 0.47 * h);
    set_capsule(parts[4 + leg], hand, shoulder, 0.045);
  }
  set_capsule(parts[2], base + Eigen::Vector3d(0, 0, hip_z + 0.08),
              base + Eigen::Vector3d(0, 0, shoulder_z - 0.10), 0.17);
  parts[3].shape = Shape::kSphere;
  parts[3].world_from_local_rotation.setIdentity();
  parts[3].world_from_local_translation = base + Eigen::Vector3d(0, 0, 0.93 * h);
  parts[3].size = {0.105, 0, 0};
  parts[3].update_bound();
}

std::vector<float> make_noise(std::mt19937_64& rng) {
  const int n = Scene::kNoiseSize;
  std::vector<float> out(static_cast<std::size_t>(n) * n, 0.0f);
  float amplitude = 1.0f;
  for (int period = 64; period >= 2; period /= 2, amplitude *= 0.55f) {
    const int cells = n / period;
    std::vector<float> lattice(static_cast<std::size_t>(cells) * cells);
    for (auto& v : lattice) v = static_cast<float>(uniform(rng, -1.0, 1.0));
    for (int y = 0; y < n; ++y) {
      const int cy = y / period;
      const float fy = static_cast<float>(y % period) / period;
      const float sy = fy * fy * (3 - 2 * fy);
      for (int x = 0; x < n; ++x) {
        const int cx = x / period;
        const float fx = static_cast<float>(x % period) / period;
        const float sx = fx * fx * (3 - 2 * fx);
        auto at = [&](int i, int j) {
          return lattice[static_cast<std::size_t>((j % cells) * cells + (i % cells))];
        };
        const float a = at(cx, cy) + sx * (at(cx + 1, cy) - at(cx, cy));
        const float b = at(cx, cy + 1) + sx * (at(cx + 1, cy + 1) - at(cx, cy + 1));
        out[static_cast<std::size_t>(y * n + x)] += amplitude * (a + sy * (b - a));
      }
    }
  }
  float peak = 1e-6f;
  for (float v : out) peak = std::max(peak, std::abs(v));
  for (float& v : out) v /= peak;
  return out;
}

// The ground (tiles or asphalt) and the light (sun or overcast), each drawn unless the options
// fix it; in the sun, its direction and strength.
void draw_ground_and_light(Scene& s, const SceneOptions& o, std::mt19937_64& rng) {
  s.ground = o.ground ? *o.ground : (uniform(rng, 0, 1) < 0.6 ? Ground::kTiles : Ground::kAsphalt);
  const Light light =
      o.light ? *o.light : (uniform(rng, 0, 1) < 0.6 ? Light::kSunny : Light::kOvercast);
  s.lighting.kind = light;
  if (light == Light::kSunny) {
    // The sun over the road's side (the shop fronts' shadow then falls on them, not the street),
    // high enough that the far building's shadow ends at the kerb.
    const double azimuth = uniform(rng, -2.7, 0.2);
    const double elevation = uniform(rng, 0.6, 1.05);
    s.lighting.to_sun = {std::cos(azimuth) * std::cos(elevation),
                         std::sin(azimuth) * std::cos(elevation), std::sin(elevation)};
    s.lighting.sun = uniform(rng, 2.6, 3.6);
    s.lighting.sky = 0.55;
  } else {
    s.lighting.sun = 0.0;
    s.lighting.sky = uniform(rng, 1.0, 1.3);
    s.lighting.sky_colour = {0.95f, 0.97f, 1.0f};
  }
}

// The ground's look: tile size, colour, the noise texture, and stains (gum, spills) on it.
void draw_ground_appearance(Scene& s, const SceneOptions& o, std::mt19937_64& rng) {
  s.tile_size = uniform(rng, 0.2, 0.4);
  const double grey = s.ground == Ground::kTiles ? uniform(rng, 135, 175) : uniform(rng, 80, 100);
  const double warm = s.ground == Ground::kTiles ? uniform(rng, 0, 14) : uniform(rng, 0, 4);
  s.ground_colour = srgb(grey, grey - 0.4 * warm, grey - warm);
  s.noise = make_noise(rng);
  const int stains = static_cast<int>(uniform(rng, 8, 16));
  for (int i = 0; i < stains; ++i) {
    const bool gum = i % 2 == 0;
    s.stains.emplace_back(uniform(rng, 0.2, 6.0), uniform(rng, o.kerb_right_y, o.wall_left_y),
                          gum ? uniform(rng, 0.006, 0.015) : uniform(rng, 0.08, 0.45),
                          gum ? uniform(rng, 0.4, 0.7) : uniform(rng, 0.15, 0.45));
  }
}

// A box along x or y (its longer half-extent) added as pieces of at most 1.5 m, so that
// culling by bounding sphere (screen tiles, shadow grid) keeps working for it.
void add_long_box(Scene& s, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                  Surface surface, std::uint32_t label, const Eigen::Vector3f& colour, int kind) {
  const int axis = half.x() >= half.y() ? 0 : 1;
  const int pieces = std::max(1, static_cast<int>(std::ceil(2 * half[axis] / 1.5)));
  for (int i = 0; i < pieces; ++i) {
    Eigen::Vector3d c = centre, h = half;
    h[axis] = half[axis] / pieces;
    c[axis] = centre[axis] - half[axis] + (2 * i + 1) * h[axis];
    Primitive b = make_box(c, h, 0.0, surface, label, colour);
    b.kind = kind;
    s.primitives.push_back(b);
  }
}

// Shop fronts on the left, a far building on the right beyond the road, the street's end,
// the kerb.
void add_street_walls(Scene& s, const SceneOptions& o) {
  const double far_x = o.street_end_x;
  add_long_box(s, {far_x / 2 - 3, o.wall_left_y + 0.25, 2.25}, {far_x / 2 + 3, 0.25, 2.25},
               Surface::kFacade, kLabelWall, srgb(200, 190, 170), 0);
  add_long_box(s, {far_x / 2 - 3, -9.25, 2.0}, {far_x / 2 + 3, 0.25, 2.0}, Surface::kFacade,
               kLabelWall, srgb(170, 160, 150), 1);
  add_long_box(s, {far_x + 0.25, (o.wall_left_y - 9.5) / 2, 3.0},
               {0.25, (o.wall_left_y + 9.5) / 2, 3.0}, Surface::kFacade, kLabelWall,
               srgb(190, 180, 165), 2);
  add_long_box(s, {far_x / 2 - 3, o.kerb_right_y - 0.075, 0.06}, {far_x / 2 + 3, 0.075, 0.06},
               Surface::kKerbStone, kLabelKerb, srgb(175, 175, 170), -1);
}

// The litter's kinds: o.bottles bottle kinds, then o.cans can kinds, drawn uniformly.
std::vector<int> draw_litter_kinds(const SceneOptions& o, std::mt19937_64& rng) {
  std::vector<int> kinds;
  for (int i = 0; i < o.bottles; ++i)
    kinds.push_back(static_cast<int>(uniform(rng, 0, kBottleKinds - 1e-9)));
  for (int i = 0; i < o.cans; ++i)
    kinds.push_back(kBottleKinds + static_cast<int>(uniform(rng, 0, kCanKinds - 1e-9)));
  return kinds;
}

// One litter object of `kind`, standing or lying, on a footprint in the window ahead that
// clears the walls and the `footprints` (x, y, radius) so far, to which its own is added
// (after 200 tries, the last place drawn).
LitterObject place_litter_object(int kind, const SceneOptions& o,
                                 std::vector<Eigen::Vector3d>& footprints, std::mt19937_64& rng) {
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(kind)];
  LitterObject obj;
  obj.kind = kind;
  obj.standing = uniform(rng, 0, 1) < o.standing_fraction;
  obj.roll = uniform(rng, 0, 2 * std::numbers::pi);
  const double yaw = uniform(rng, 0, 2 * std::numbers::pi);
  const double foot = obj.standing ? k.radius : k.length / 2;
  Eigen::Vector2d c;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double d = uniform(rng, o.litter_near_m, o.litter_far_m);
    const double bearing = uniform(rng, -o.litter_half_angle, o.litter_half_angle);
    c = {d * std::cos(bearing), d * std::sin(bearing)};
    bool free = c.y() < o.wall_left_y - foot - 0.1 && c.y() > o.kerb_right_y + foot + 0.1;
    for (const auto& f : footprints)
      if ((c - f.head<2>()).norm() < f.z() + foot + 0.08) free = false;
    if (free) break;
  }
  footprints.emplace_back(c.x(), c.y(), foot);
  if (obj.standing) {
    obj.axis_world = Eigen::Vector3d::UnitZ();
    obj.base_world = {c.x(), c.y(), 0.0};
  } else {
    obj.axis_world = {std::cos(yaw), std::sin(yaw), 0.0};
    obj.base_world = Eigen::Vector3d(c.x(), c.y(), k.radius) - obj.axis_world * (k.length / 2);
  }
  return obj;
}

// The photos' grounds (SceneOptions::rough_ground), drawn from `rng` (the wear's stream): half
// the streets get soil or gravel, with its colour, instead of their paving.
void draw_rough_ground(Scene& s, std::mt19937_64& rng) {
  if (uniform(rng, 0, 1) >= 0.5) return;
  const bool soil = uniform(rng, 0, 1) < 0.5;
  s.ground = soil ? Ground::kSoil : Ground::kGravel;
  const double v = soil ? uniform(rng, 85, 125) : uniform(rng, 120, 160);
  const double warm = soil ? uniform(rng, 18, 34) : uniform(rng, 2, 12);
  s.ground_colour = srgb(v, v - 0.55 * warm, v - warm);
}

// Wear for each litter object with probability `share` (drawn from `rng`, the wear's stream);
// a crushed lying object is lowered so that it still lies on the ground.
// The pose of a litter object's surface of revolution: its axis, turned by its roll.
Eigen::Matrix3d litter_rotation(const LitterObject& obj) {
  return frame_with_z(obj.axis_world) * Eigen::AngleAxisd(obj.roll, Eigen::Vector3d::UnitZ());
}

void wear_litter(Scene& s, double share, std::mt19937_64& rng) {
  for (LitterObject& obj : s.litter) {
    if (uniform(rng, 0, 1) >= share) continue;
    const LitterKind& k = litter_catalog()[static_cast<std::size_t>(obj.kind)];
    const Eigen::Vector3d up_local = litter_rotation(obj).transpose() * Eigen::Vector3d::UnitZ();
    obj.wear = draw_litter_wear(k.cls == LitterClass::kCan, obj.standing, up_local, rng);
    if (!obj.standing) obj.base_world.z() = k.radius * obj.wear.crush;
  }
}

// The surface of revolution of litter object i.
Primitive make_litter_primitive(const LitterObject& obj, std::size_t i) {
  Primitive p;
  p.shape = Shape::kRevolution;
  p.surface = Surface::kLitter;
  p.kind = obj.kind;
  p.world_from_local_rotation = litter_rotation(obj);
  p.world_from_local_translation = obj.base_world;
  p.label = kLabelObjectBase + static_cast<std::uint32_t>(i);
  p.owner = static_cast<int>(i);
  p.update_bound();
  return p;
}

// Clutter: paper and leaves lying flat, not on top of the litter's `footprints`.
void add_clutter(Scene& s, const SceneOptions& o, const std::vector<Eigen::Vector3d>& footprints,
                 std::mt19937_64& rng) {
  for (int i = 0; i < o.clutter; ++i) {
    const bool paper = uniform(rng, 0, 1) < 0.35;
    Eigen::Vector2d c;
    for (int attempt = 0; attempt < 50; ++attempt) {
      c = {uniform(rng, 0.3, 6.0), uniform(rng, o.kerb_right_y + 0.05, o.wall_left_y - 0.05)};
      bool free = true;
      for (const auto& f : footprints)
        if ((c - f.head<2>()).norm() < f.z() + 0.12) free = false;
      if (free) break;
    }
    const Eigen::Vector3d half =
        paper ? Eigen::Vector3d(uniform(rng, 0.04, 0.10), uniform(rng, 0.03, 0.07), 0.001)
              : Eigen::Vector3d(uniform(rng, 0.015, 0.035), uniform(rng, 0.01, 0.02), 0.0012);
    const Eigen::Vector3f colour =
        paper ? srgb(uniform(rng, 200, 245), uniform(rng, 200, 240), uniform(rng, 190, 235))
              : srgb(uniform(rng, 90, 170), uniform(rng, 60, 130), uniform(rng, 20, 50));
    s.primitives.push_back(make_box({c.x(), c.y(), half.z()}, half, uniform(rng, 0, 3.2),
                                    paper ? Surface::kPaper : Surface::kLeaf, kLabelClutter,
                                    colour));
  }
}

// Pedestrians crossing the street, each with its kPedestrianParts primitives (posed later by
// Scene::set_time), from s.first_dynamic on.
void add_pedestrians(Scene& s, const SceneOptions& o, std::mt19937_64& rng) {
  s.first_dynamic = s.primitives.size();
  for (int i = 0; i < o.pedestrians; ++i) {
    Pedestrian ped;
    ped.x = uniform(rng, 1.8, 4.5);
    ped.y_min = o.kerb_right_y - 2.0;
    ped.y_max = o.wall_left_y - 0.4;
    ped.y0 = uniform(rng, ped.y_min, ped.y_max);
    ped.speed = (uniform(rng, 0, 1) < 0.5 ? -1 : 1) * uniform(rng, 0.9, 1.5);
    ped.height = uniform(rng, 1.55, 1.85);
    ped.shirt = srgb(uniform(rng, 20, 230), uniform(rng, 20, 230), uniform(rng, 20, 230));
    ped.trousers = srgb(uniform(rng, 20, 90), uniform(rng, 20, 90), uniform(rng, 30, 120));
    ped.skin = srgb(uniform(rng, 120, 230), uniform(rng, 90, 190), uniform(rng, 70, 160));
    s.pedestrians.push_back(ped);
    for (int part = 0; part < kPedestrianParts; ++part) {
      Primitive p;
      p.surface = part == 3 ? Surface::kSkin : Surface::kCloth;
      p.colour = part < 2 ? ped.trousers : part == 3 ? ped.skin : ped.shirt;
      p.label = kLabelPedestrian;
      p.owner = i;
      s.primitives.push_back(p);
    }
  }
}

}  // namespace

void Primitive::update_bound() {
  bound_centre = world_from_local_translation;
  switch (shape) {
    case Shape::kBox:
      bound_radius = size.norm();
      break;
    case Shape::kSphere:
      bound_radius = size.x();
      break;
    case Shape::kCapsule:
      bound_radius = size.x() + size.y();
      break;
    case Shape::kRevolution: {
      const LitterKind& k = litter_catalog()[static_cast<std::size_t>(kind)];
      bound_centre =
          world_from_local_translation + world_from_local_rotation.col(2) * (k.length / 2);
      bound_radius = std::hypot(k.length / 2, k.radius * 1.3);
      break;
    }
  }
}

const char* to_string(Ground g) {
  switch (g) {
    case Ground::kTiles:
      return "tiles";
    case Ground::kAsphalt:
      return "asphalt";
    case Ground::kSoil:
      return "soil";
    case Ground::kGravel:
      return "gravel";
  }
  return "tiles";
}
const char* to_string(Light l) { return l == Light::kSunny ? "sunny" : "overcast"; }

Eigen::Vector3d LitterObject::centre_world() const {
  const double length = litter_catalog()[static_cast<std::size_t>(kind)].length;
  return base_world + axis_world * (length / 2);
}

Eigen::Vector2d Pedestrian::position(double t_s, int* direction) const {
  const double span = y_max - y_min;
  const double s = (y0 - y_min) + walked + pace * speed * (t_s - anchor_s);
  double m = std::fmod(s, 2 * span);
  if (m < 0) m += 2 * span;
  const int sign = speed >= 0 ? 1 : -1;
  double y;
  int dir;
  if (m <= span) {
    y = y_min + m;
    dir = sign;
  } else {
    y = y_min + 2 * span - m;
    dir = -sign;
  }
  if (direction) *direction = dir;
  return {x + sidestep, y};
}

std::string SceneOptions::validate() const {
  if (bottles < 0 || cans < 0 || pedestrians < 0 || clutter < 0)
    return "counts of bottles, cans, pedestrians and clutter must be >= 0";
  if (bottles + cans > 40) return "at most 40 litter objects";
  if (!(litter_near_m > 0.1 && litter_far_m > litter_near_m + 0.2))
    return "need 0.1 < litter_near_m and litter_far_m > litter_near_m + 0.2";
  if (!(litter_half_angle > 0 && litter_half_angle < 1.5)) return "litter_half_angle in (0, 1.5)";
  if (!(standing_fraction >= 0 && standing_fraction <= 1)) return "standing_fraction in [0, 1]";
  if (!(worn_share >= 0 && worn_share <= 1)) return "worn_share in [0, 1]";
  if (!(wall_left_y > 1.0 && kerb_right_y < -0.5))
    return "need wall_left_y > 1, kerb_right_y < -0.5";
  if (!(street_end_x > litter_far_m + 1)) return "street_end_x must lie beyond the litter";
  return {};
}

void Scene::set_time(double t_s) {
  if (obstacle) walk_around_obstacle(*this, t_s);
  time_s = t_s;
  for (std::size_t p = 0; p < pedestrians.size(); ++p)
    pose_pedestrian(pedestrians[p], t_s, &primitives[first_dynamic + p * kPedestrianParts]);
}

// The street scene, drawn from `seed` in this order: ground and light, the ground's look, the
// walls and kerb, the litter, the clutter, the pedestrians (posed at t = 0); the rough ground
// and the litter's wear from a second stream, so that asking for them moves nothing else.
Scene make_street_scene(std::uint64_t seed, const SceneOptions& o) {
  require_valid(o, "make_street_scene");
  std::mt19937_64 rng(seed);
  Scene s;
  s.seed = seed;
  s.wall_left_y = o.wall_left_y;
  s.kerb_right_y = o.kerb_right_y;
  draw_ground_and_light(s, o, rng);
  draw_ground_appearance(s, o, rng);
  add_street_walls(s, o);
  std::vector<Eigen::Vector3d> footprints;  // the litter's: x, y, radius
  for (int kind : draw_litter_kinds(o, rng)) {
    s.litter.push_back(place_litter_object(kind, o, footprints, rng));
  }
  std::mt19937_64 wear_rng(seed ^ 0x9E3779B97F4A7C15ULL);  // the wear's own stream
  if (o.rough_ground && !o.ground) draw_rough_ground(s, wear_rng);
  if (o.worn_share > 0) wear_litter(s, o.worn_share, wear_rng);
  for (std::size_t i = 0; i < s.litter.size(); ++i) {
    s.primitives.push_back(make_litter_primitive(s.litter[i], i));
  }
  add_clutter(s, o, footprints, rng);
  add_pedestrians(s, o, rng);
  s.set_time(0.0);
  return s;
}

const std::vector<std::string>& scene_names() {
  static const std::vector<std::string> names = {"street", "street-sunny", "street-overcast",
                                                 "plane-cylinder", "empty"};
  return names;
}

Scene make_named_scene(const std::string& name, std::uint64_t seed, double worn_share,
                       bool rough_ground) {
  SceneOptions o;
  o.worn_share = worn_share;
  o.rough_ground = rough_ground;
  if (name == "street") return make_street_scene(seed, o);
  if (name == "street-sunny" || name == "street-overcast") {
    o.light = name == "street-sunny" ? Light::kSunny : Light::kOvercast;
    return make_street_scene(seed, o);
  }
  if (name == "plane-cylinder" || name == "empty") {
    o.bottles = 0;
    o.cans = name == "plane-cylinder" ? 1 : 0;
    o.pedestrians = 0;
    o.clutter = 0;
    o.standing_fraction = 1.0;
    o.light = Light::kOvercast;
    return make_street_scene(seed, o);
  }
  std::string known;
  for (const auto& n : scene_names()) known += (known.empty() ? "" : ", ") + n;
  throw InvalidOptions("make_named_scene: unknown scene '" + name + "' (known: " + known + ")");
}

const LitterWear* worn_litter(const Scene& scene, const Primitive& p) {
  if (p.shape != Shape::kRevolution || p.owner < 0 ||
      static_cast<std::size_t>(p.owner) >= scene.litter.size())
    return nullptr;
  const LitterWear& w = scene.litter[static_cast<std::size_t>(p.owner)].wear;
  return w.plain() ? nullptr : &w;
}

const Primitive* litter_primitive(const Scene& scene, int k) {
  for (const auto& p : scene.primitives)
    if (p.shape == Shape::kRevolution && p.owner == k) return &p;
  return nullptr;
}

}  // namespace osr::sim
