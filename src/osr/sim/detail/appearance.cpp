#include "osr/sim/detail/appearance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "osr/sim/litter_catalog.hpp"

namespace osr::sim::detail {
namespace {

float noise_at(const Scene& s, double u, double v) {
  const int n = Scene::kNoiseSize;
  const double fu = std::floor(u), fv = std::floor(v);
  const int iu = static_cast<int>(static_cast<long long>(fu) & (n - 1));
  const int iv = static_cast<int>(static_cast<long long>(fv) & (n - 1));
  const int iu1 = (iu + 1) & (n - 1), iv1 = (iv + 1) & (n - 1);
  const float au = static_cast<float>(u - fu), av = static_cast<float>(v - fv);
  const float* t = s.noise.data();
  const float a = t[iv * n + iu] + au * (t[iv * n + iu1] - t[iv * n + iu]);
  const float b = t[iv1 * n + iu] + au * (t[iv1 * n + iu1] - t[iv1 * n + iu]);
  return a + av * (b - a);
}

float hash01(std::uint64_t a, std::uint64_t b, std::uint64_t seed) {
  return static_cast<float>(mix64(a * 0x100000001B3ULL ^ mix64(b ^ seed)) >> 40) / 16777216.0f;
}

// Grass over the rough grounds, in patches: its share 0 … 1 at (x, y).
float grass_share(const Scene& s, double x, double y) {
  const float patch =
      noise_at(s, x / 0.6 + 57, y / 0.6 + 211) + 0.35f * noise_at(s, x / 0.08 + 5, y / 0.08 + 9);
  return std::clamp((patch - 0.3f) * 3.0f, 0.0f, 1.0f);
}

// Grass: tufts a centimetre across with dark gaps between them, green and dry.
Eigen::Vector3f grass_albedo(const Scene& s, double x, double y) {
  const float tuft = noise_at(s, x / 0.008 + 3, y / 0.008 + 7);
  const float dry = std::clamp(0.5f + 1.5f * noise_at(s, x / 0.07 + 19, y / 0.07 + 23), 0.0f, 1.0f);
  const Eigen::Vector3f green(0.045f, 0.10f, 0.025f), straw(0.22f, 0.18f, 0.08f);
  return (green * (1 - dry) + straw * dry) * std::clamp(0.9f + 1.4f * tuft, 0.25f, 1.6f);
}

// A round stone of a sparse field of them (cells of `cell` m, one stone in a share `density`
// of the cells): its brightness factor at (x, y), or 0 off the stones.
float stone_at(const Scene& s, double x, double y, double cell, float density, std::uint64_t salt) {
  const double gx = x / cell, gy = y / cell;
  const auto cx = static_cast<std::uint64_t>(std::floor(gx) + 1e7),
             cy = static_cast<std::uint64_t>(std::floor(gy) + 1e7);
  if (hash01(cx, cy, s.seed + salt) >= density) return 0.0f;
  const double px = std::floor(gx) + 0.3 + 0.4 * hash01(cx, cy, s.seed + salt + 1);
  const double py = std::floor(gy) + 0.3 + 0.4 * hash01(cx, cy, s.seed + salt + 2);
  const double r = 0.15 + 0.2 * hash01(cx, cy, s.seed + salt + 3);
  const double d = std::hypot(gx - px, gy - py) / r;
  if (d >= 1) return 0.0f;
  return (0.6f + 0.9f * hash01(cx, cy, s.seed + salt + 4)) * static_cast<float>(1.0 - 0.3 * d * d);
}

// Soil: crumbs, clods, damp patches, sparse pebbles, grass.
Eigen::Vector3f soil_albedo(const Scene& s, double x, double y, float fine, float mid) {
  const float crumb = hash01(static_cast<std::uint64_t>(std::floor(x / 0.002) + 1e7),
                             static_cast<std::uint64_t>(std::floor(y / 0.002) + 1e7), s.seed);
  const float clod = noise_at(s, x / 0.03 + 31, y / 0.03 + 47);
  const float damp = std::clamp(noise_at(s, x / 0.25 + 77, y / 0.25 + 3) * 2.0f, 0.0f, 0.45f);
  Eigen::Vector3f c = s.ground_colour * (0.75f + 0.25f * crumb + 0.15f * fine + 0.2f * mid) *
                      (1.0f + 0.3f * clod) * (1.0f - damp);
  if (const float stone = stone_at(s, x, y, 0.02, 0.12f, 11); stone > 0)
    c = Eigen::Vector3f(0.16f, 0.15f, 0.13f) * stone;
  const float g = grass_share(s, x, y);
  return g > 0 ? Eigen::Vector3f(c * (1 - g) + grass_albedo(s, x, y) * g) : c;
}

// Gravel: stones 1–3 cm of many greys, dark gaps between them, patches of grass.
Eigen::Vector3f gravel_albedo(const Scene& s, double x, double y, float fine) {
  const double cell = 0.018;
  const double gx = x / cell, gy = y / cell;
  const double fx = std::floor(gx), fy = std::floor(gy);
  // The nearest of the jittered stone centres of the 3×3 cells around (Worley noise).
  double best = 1e9, second = 1e9;
  float shade_of = 1;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      const auto cx = static_cast<std::uint64_t>(fx + i + 1e7),
                 cy = static_cast<std::uint64_t>(fy + j + 1e7);
      const double px = fx + i + hash01(cx, cy, s.seed + 2),
                   py = fy + j + hash01(cx, cy, s.seed + 3);
      const double d = std::hypot(gx - px, gy - py);
      if (d < best) {
        second = best;
        best = d;
        shade_of = hash01(cx, cy, s.seed + 4);
      } else if (d < second) {
        second = d;
      }
    }
  // Rounded stones: darker toward their rims, dark gaps where two cells meet.
  const float gap = static_cast<float>(std::clamp((second - best) * 3.0, 0.0, 1.0));
  const float round = static_cast<float>(std::max(0.3, 1.0 - 0.9 * best * best));
  const Eigen::Vector3f tint(1.0f + 0.12f * (shade_of - 0.5f), 1.0f,
                             1.0f - 0.12f * (shade_of - 0.5f));
  Eigen::Vector3f c = s.ground_colour.cwiseProduct(tint) *
                      (0.45f + 0.85f * shade_of + 0.08f * fine) * round * (0.2f + 0.8f * gap);
  const float g = grass_share(s, x, y);
  return g > 0 ? Eigen::Vector3f(c * (1 - g) + grass_albedo(s, x, y) * g) : c;
}

Eigen::Vector3f ground_albedo(const Scene& s, double x, double y) {
  const float fine = noise_at(s, x / 0.003, y / 0.003);
  const float mid = noise_at(s, x / 0.021 + 91, y / 0.021 + 37);
  const float large = noise_at(s, x / 0.09 + 13, y / 0.09 + 171);
  const bool road = y < s.kerb_right_y - 0.15;  // beyond the kerb: the road's asphalt
  Eigen::Vector3f c;
  if (s.ground == Ground::kTiles && !road) {
    const double ts = s.tile_size;
    const double half_w = ts / 2;  // rectangular tiles, running bond
    const double row = std::floor(y / half_w);
    const double xs = x + (static_cast<long long>(row) % 2 == 0 ? 0.0 : ts / 2);
    const double col = std::floor(xs / ts);
    const double gx = xs - col * ts, gy = y - row * half_w;
    const double grout = 0.005;
    const float tile = hash01(static_cast<std::uint64_t>(col + 1e6),
                              static_cast<std::uint64_t>(row + 1e6), s.seed);
    if (gx < grout || gy < grout) {
      c = s.ground_colour * (0.55f + 0.1f * fine);
    } else {
      const float edge =
          static_cast<float>(std::min({gx - grout, gy - grout, ts - gx, half_w - gy}));
      const float bevel = edge < 0.004f ? 0.85f + 0.15f * edge / 0.004f : 1.0f;
      // Grain of the concrete: mm-sized light and dark grains (texture for stereo, too).
      const float grain = hash01(static_cast<std::uint64_t>(std::floor(x / 0.003) + 1e7),
                                 static_cast<std::uint64_t>(std::floor(y / 0.003) + 1e7), s.seed);
      c = s.ground_colour * (0.80f + 0.28f * tile + 0.10f * fine + 0.06f * mid + 0.14f * grain) *
          bevel;
    }
  } else if (s.ground == Ground::kSoil && !road) {
    c = soil_albedo(s, x, y, fine, mid);
  } else if (s.ground == Ground::kGravel && !road) {
    c = gravel_albedo(s, x, y, fine);
  } else {
    // Aggregate: light and dark stones a few mm across.
    const float stone = hash01(static_cast<std::uint64_t>(std::floor(x / 0.004) + 1e7),
                               static_cast<std::uint64_t>(std::floor(y / 0.004) + 1e7), s.seed);
    const float speck = stone > 0.93f ? 1.6f : (stone < 0.08f ? 0.6f : 1.0f);
    const Eigen::Vector3f asphalt = road ? Eigen::Vector3f(0.075f, 0.075f, 0.08f) : s.ground_colour;
    c = asphalt * (speck * (0.9f + 0.18f * fine) + 0.12f * mid);
  }
  c *= 1.0f + 0.14f * large;
  for (const auto& st : s.stains) {
    const double dx = x - st.x(), dy = y - st.y();
    const double r = st.z();
    if (std::abs(dx) > r || std::abs(dy) > r) continue;
    // Irregular outline: the radius wobbles with the noise.
    const double d2 =
        (dx * dx + dy * dy) / (r * r) * (1.0 + 0.35 * noise_at(s, x / 0.04, y / 0.04));
    if (d2 < 1.0) c *= static_cast<float>(1.0 - st.w() * (1.0 - d2 * d2));
  }
  return c.cwiseMax(0.0f);
}

Eigen::Vector3f facade_albedo(const Scene& s, const Primitive& p, const Eigen::Vector3d& local,
                              const Eigen::Vector3d& world, bool& glass) {
  glass = false;
  const bool along_x = p.size.x() >= p.size.y();
  const double u = along_x ? world.x() : world.y();
  const double z = world.z();
  const double seg_w = 4.2;
  const double seg = std::floor(u / seg_w);
  const double su = u - seg * seg_w;
  const auto segi =
      static_cast<std::uint64_t>(seg + 1e6) + 977 * static_cast<std::uint64_t>(p.kind);
  const float h1 = hash01(segi, 1, s.seed), h2 = hash01(segi, 2, s.seed),
              h3 = hash01(segi, 3, s.seed);
  Eigen::Vector3f base(0.25f + 0.45f * h1, 0.22f + 0.40f * h2, 0.20f + 0.35f * h3);
  const float grain = 1.0f + 0.06f * noise_at(s, u / 0.01, z / 0.01);
  if (z < 0.40) return base * 0.55f * grain;                   // plinth
  if (z > 2.85 && z < 3.35 && su > 0.3 && su < seg_w - 0.3) {  // shop sign
    Eigen::Vector3f sign(0.1f + 0.8f * h3, 0.1f + 0.7f * h1, 0.1f + 0.6f * h2);
    const bool letter =
        std::fmod(su * 7.0, 1.0) < 0.55 && z > 2.97 && z < 3.23 && su > 0.8 && su < seg_w - 0.8;
    return letter ? Eigen::Vector3f(0.85f, 0.85f, 0.8f) : sign;
  }
  if (z > 0.45 && z < 2.7 && su > 0.35 && su < seg_w - 0.35) {
    const bool frame = z < 0.5 || z > 2.65 || su < 0.4 || su > seg_w - 0.4 ||
                       std::abs(su - seg_w * (0.35 + 0.3 * h2)) < 0.03;
    if (frame) return Eigen::Vector3f(0.08f, 0.08f, 0.09f);
    glass = true;
    // Window: dark interior with some goods on shelves.
    const float shelf = std::fmod(z, 0.45) < 0.05 ? 0.5f : 1.0f;
    const float goods = 0.5f + 0.5f * noise_at(s, u / 0.05 + 40 * h1, z / 0.05);
    return Eigen::Vector3f(0.05f, 0.055f, 0.06f) * (0.6f + goods) * shelf;
  }
  (void)local;
  return base * grain;
}

struct LitterSurface {
  Eigen::Vector3f albedo;
  float transparency;
  float specular;
  float shininess;
};

// Dirt smeared on worn litter: 0 … 1 at `local` (the round shape's point).
float dirt_at(const Scene& s, const LitterWear& w, const Eigen::Vector3d& local) {
  if (w.dirt <= 0) return 0.0f;
  const double off = (w.pattern & 0xFF) * 1.7;
  const float n = noise_at(s, (local.x() + local.y()) / 0.015 + off, local.z() / 0.02 + off);
  return std::clamp((2.0f * n + 2.0f * w.dirt - 1.0f) * 1.5f, 0.0f, 1.0f) * 0.85f;
}

// Whether the label is still there at angle share a (0 … 1 around the axis) and height z: a
// torn label keeps label_left of the circumference, with a ragged edge.
bool label_left_at(const Scene& s, const LitterWear& w, double a, double z) {
  if (w.label_left >= 1) return true;
  const double start = (w.pattern >> 8 & 0xFF) / 255.0;
  const double ragged = 0.05 * noise_at(s, z / 0.004 + (w.pattern & 0xFF), 5.0);
  return std::fmod(a - start + 2.0, 1.0) < w.label_left + ragged;
}

// The surface of the catalogue's kind at `local`, with a torn label when worn.
LitterSurface catalogue_surface(const Scene& s, const LitterKind& k, const Eigen::Vector3d& local,
                                const LitterWear* wear) {
  const double z = local.z();
  const double phi = std::atan2(local.y(), local.x());
  const double a = (phi + std::numbers::pi) / (2 * std::numbers::pi);  // 0 … 1 around the axis
  LitterSurface out{k.body_colour, k.transparency, k.metallic ? 0.9f : 0.55f,
                    k.metallic ? 40.0f : 90.0f};
  if (z >= k.cap_z0 - 1e-4) {
    // Cap: ribbed side, flat top.
    const float rib = 0.85f + 0.15f * static_cast<float>(std::cos(phi * 60));
    out = {k.cap_colour * rib, 0.0f, k.metallic ? 0.8f : 0.25f, 30.0f};
  } else if (k.label_z1 > k.label_z0 && z >= k.label_z0 && z <= k.label_z1 &&
             (!wear || label_left_at(s, *wear, a, z))) {
    // Label: base colour, a printed band and "text" blocks.
    const double u = (z - k.label_z0) / (k.label_z1 - k.label_z0);
    const bool band = u > 0.62 && u < 0.78;
    const bool text = u > 0.25 && u < 0.5 && std::fmod(a * 23.0, 1.0) < 0.6 && a > 0.1 && a < 0.45;
    const bool logo = std::abs(u - 0.4) < 0.22 && std::abs(a - 0.75) < 0.09;
    Eigen::Vector3f c = k.label_colour;
    if (band || text) c = k.print_colour;
    if (logo) c = k.print_colour * 0.5f + k.label_colour * 0.2f;
    out = {c, 0.0f, k.metallic ? 0.7f : 0.3f, k.metallic ? 30.0f : 60.0f};
  } else if (k.ring_pitch > 0) {
    const float ring =
        0.5f + 0.5f * static_cast<float>(std::cos(2 * std::numbers::pi * z / k.ring_pitch));
    out.transparency *= 1.0f - 0.35f * ring * ring;
  }
  return out;
}

// The surface of litter primitive p at `local`: its kind's, worn and dirty if `wear` (its
// worn_litter) is set.
LitterSurface litter_surface(const Scene& s, const Primitive& p, const Eigen::Vector3d& local,
                             const LitterWear* wear) {
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(p.kind)];
  LitterSurface out = catalogue_surface(s, k, local, wear);
  if (const float d = wear ? dirt_at(s, *wear, local) : 0.0f; d > 0) {
    const Eigen::Vector3f mud(0.12f, 0.09f, 0.05f);
    out.albedo = out.albedo * (1 - d) + mud * d;
    out.transparency *= 1 - d;
    out.specular *= 1 - 0.8f * d;
  }
  return out;
}

}  // namespace

ShadowGrid::ShadowGrid(const Scene& scene, double cell) : cell_(cell) {
  nx_ = static_cast<int>(std::ceil(26.0 / cell));
  ny_ = static_cast<int>(std::ceil(22.0 / cell));
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  const Eigen::Vector3d L = scene.lighting.to_sun;
  if (scene.lighting.sun <= 0 || L.z() <= 0.02) return;
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    double xmin = 1e18, xmax = -1e18, ymin = 1e18, ymax = -1e18;
    for (int c = 0; c < 8; ++c) {
      Eigen::Vector3d q =
          p.bound_centre +
          p.bound_radius * Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
      if (p.shape == Shape::kBox) {  // boxes: their own corners are tighter
        q = p.world_from_local_translation +
            p.world_from_local_rotation * p.size.cwiseProduct(Eigen::Vector3d(
                                              c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1));
      }
      const double zc = std::max(q.z(), 0.0);
      for (const Eigen::Vector3d& g :
           {Eigen::Vector3d(q.x(), q.y(), 0), Eigen::Vector3d(q - (zc / L.z()) * L)}) {
        xmin = std::min(xmin, g.x());
        xmax = std::max(xmax, g.x());
        ymin = std::min(ymin, g.y());
        ymax = std::max(ymax, g.y());
      }
    }
    const int i0 = std::max(0, static_cast<int>(std::floor((xmin - x0_) / cell_)));
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((xmax - x0_) / cell_)));
    const int j0 = std::max(0, static_cast<int>(std::floor((ymin - y0_) / cell_)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((ymax - y0_) / cell_)));
    for (int j = j0; j <= j1; ++j)
      for (int ii = i0; ii <= i1; ++ii)
        cells_[static_cast<std::size_t>(j) * nx_ + ii].push_back(static_cast<int>(i));
  }
}

const std::vector<int>& ShadowGrid::at(double x, double y, bool& all) const {
  const int i = static_cast<int>(std::floor((x - x0_) / cell_));
  const int j = static_cast<int>(std::floor((y - y0_) / cell_));
  all = i < 0 || j < 0 || i >= nx_ || j >= ny_;
  if (all) return empty_;
  return cells_[static_cast<std::size_t>(j) * nx_ + i];
}

namespace {

// What a surface point reflects: diffuse albedo (linear RGB), the share of light it lets
// through, and the strength and exponent of its specular lobe.
struct Material {
  Eigen::Vector3f albedo = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  float transparency = 0.0f;
  float specular = 0.0f;
  float shininess = 20.0f;
};

// Radiance of the sky along `ray` (nothing hit): brighter towards the zenith.
Eigen::Vector3f sky_radiance(const Lighting& light, const Ray& ray) {
  const float up = static_cast<float>(std::max(ray.direction.z(), 0.0));
  return light.sky_colour * static_cast<float>(light.sky) * (1.6f + 1.2f * up);
}

// The material at world point `p` of `hit`: the ground's texture when `prim` is null, else the
// texture of the primitive's surface kind (shop glass and litter also reflect and transmit);
// `wear`: the primitive's worn_litter.
Material material_at(const Scene& scene, const Primitive* prim, const LitterWear* wear,
                     const Hit& hit, const Eigen::Vector3d& p) {
  Material m;
  if (!prim) {
    m.albedo = ground_albedo(scene, p.x(), p.y());
    return m;
  }
  switch (prim->surface) {
    case Surface::kFacade: {
      bool glass = false;
      m.albedo = facade_albedo(scene, *prim, hit.local, p, glass);
      if (glass) {
        m.specular = 0.6f;
        m.shininess = 200.0f;
      }
      break;
    }
    case Surface::kKerbStone:
      m.albedo =
          prim->colour * (0.92f + 0.12f * noise_at(scene, p.x() / 0.004, (p.y() + p.z()) / 0.004));
      break;
    case Surface::kPaper:
      m.albedo = prim->colour *
                 (0.95f + 0.05f * noise_at(scene, hit.local.x() / 0.002, hit.local.y() / 0.002));
      if (std::fmod(std::abs(hit.local.y()) * 90.0, 1.0) < 0.3 &&
          std::abs(hit.local.x()) < prim->size.x() * 0.8)
        m.albedo *= 0.55f;  // printed lines
      break;
    case Surface::kLeaf:
      m.albedo = prim->colour *
                 (0.85f + 0.2f * noise_at(scene, hit.local.x() / 0.002, hit.local.y() / 0.002));
      break;
    case Surface::kCloth:
      m.albedo = prim->colour *
                 (0.9f + 0.1f * noise_at(scene, hit.local.x() / 0.003, hit.local.z() / 0.003));
      break;
    case Surface::kSkin:
      m.albedo = hit.local.z() > 0.02 ? Eigen::Vector3f(0.05f, 0.04f, 0.03f)  // hair
                                      : prim->colour;
      break;
    case Surface::kLitter: {
      const LitterSurface ls = litter_surface(scene, *prim, hit.local, wear);
      m.albedo = ls.albedo;
      m.transparency = ls.transparency;
      m.specular = ls.specular;
      m.shininess = ls.shininess;
      break;
    }
  }
  return m;
}

// Direct sun at `p` (normal `n`) as sun·(n·L), 0 when facing away or, with `shadows`, when
// something lies between it and the sun (ground points test only the grid's candidates).
float sun_term(const Scene& scene, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
               const Primitive* prim, const ShadowGrid* grid, bool shadows) {
  const Lighting& light = scene.lighting;
  const Eigen::Vector3d L = light.to_sun;
  const double ndl = n.dot(L);
  if (!(light.sun > 0 && ndl > 0)) return 0.0f;
  bool lit = true;
  if (shadows) {
    const Ray shadow_ray{p + n * 1e-4, L};
    if (!prim && grid) {
      bool all = false;
      const auto& cands = grid->at(p.x(), p.y(), all);
      lit = !any_hit(scene, shadow_ray, 1e3, cands, !all);
    } else {
      lit = !any_hit(scene, shadow_ray, 1e3);
    }
  }
  return lit ? static_cast<float>(light.sun * ndl) : 0.0f;
}

// Diffuse radiance: albedo times sun (`sun`) plus sky from the upper hemisphere, less for
// clear plastic, which scatters little light itself.
Eigen::Vector3f diffuse_radiance(const Lighting& light, const Material& m, const Eigen::Vector3d& n,
                                 float sun) {
  const float sky_term = static_cast<float>(light.sky * (0.55 + 0.45 * n.z()));
  // Clear plastic scatters little light itself: most of what it shows comes through it.
  const float diffuse_share = m.transparency > 0 ? 1.0f - 0.8f * m.transparency : 1.0f;
  return m.albedo.cwiseProduct(light.sun_colour * sun + light.sky_colour * sky_term) *
         diffuse_share;
}

// Adds to `colour` the sun's highlight (when `sun` > 0) and the sky reflected at grazing
// angles; `v` points from the surface to the viewer, cos_v = n·v clamped to [0, 1].
void add_reflections(const Lighting& light, const Material& m, const Eigen::Vector3d& n,
                     const Eigen::Vector3d& v, double cos_v, float sun, Eigen::Vector3f& colour) {
  const Eigen::Vector3d L = light.to_sun;
  const double ndl = n.dot(L);
  const Eigen::Vector3d r = 2 * ndl * n - L;
  const double rv = std::max(0.0, r.dot(v));
  const float fresnel = 0.04f + 0.96f * static_cast<float>(std::pow(1.0 - cos_v, 5.0));
  if (sun > 0)
    colour += light.sun_colour *
              (m.specular * static_cast<float>(light.sun * std::pow(rv, m.shininess)) * 6.0f);
  // Sky reflected at grazing angles (what outlines clear bottles and glass).
  colour += light.sky_colour * static_cast<float>(light.sky) * (m.specular * fresnel * 0.8f);
}

// The normal of a dented surface: the smooth normal tilted by a crumple pattern that moves
// with the object (from `local`, the round shape's point), kept facing the viewer `v`.
Eigen::Vector3d dented_normal(const Scene& s, const LitterWear& w, const Eigen::Vector3d& local,
                              const Eigen::Vector3d& n, const Eigen::Vector3d& v) {
  const double off = (w.pattern >> 16 & 0xFF) * 2.3;
  const double a = std::atan2(local.y(), local.x()) * 0.03 / 0.011;  // ≈ 11 mm crumples
  const double z = local.z() / 0.011;
  const Eigen::Vector3d tilt(noise_at(s, a + off, z), noise_at(s, a + off + 71, z + 13),
                             noise_at(s, a + off + 143, z + 29));
  Eigen::Vector3d d = (n + 1.8 * w.dents * tilt).normalized();
  if (d.dot(v) < 0.05) d = n;
  return d;
}

}  // namespace

Eigen::Vector3f shade(const Scene& scene, const Ray& ray, const Hit& hit, const ShadowGrid* grid,
                      bool shadows, int depth) {
  const Lighting& light = scene.lighting;
  if (!hit.hit()) return sky_radiance(light, ray);
  const Eigen::Vector3d p = ray.origin + hit.t * ray.direction;
  const Primitive* prim =
      hit.primitive >= 0 ? &scene.primitives[static_cast<std::size_t>(hit.primitive)] : nullptr;
  Eigen::Vector3d n = hit.normal;
  const LitterWear* wear = prim ? worn_litter(scene, *prim) : nullptr;
  if (wear && wear->dents > 0) n = dented_normal(scene, *wear, hit.local, n, -ray.direction);
  const Material m = material_at(scene, prim, wear, hit, p);
  const float sun = sun_term(scene, p, n, prim, grid, shadows);
  Eigen::Vector3f colour = diffuse_radiance(light, m, n, sun);
  const Eigen::Vector3d v = -ray.direction;
  const double cos_v = std::clamp(n.dot(v), 0.0, 1.0);
  if (m.specular > 0) add_reflections(light, m, n, v, cos_v, sun, colour);
  if (m.transparency > 0 && depth < 2) {
    // See-through: what lies behind, filtered by the albedo, more of it seen head-on.
    const float t_eff = m.transparency * static_cast<float>(0.15 + 0.85 * std::pow(cos_v, 0.6));
    // Crumpled walls bend what is seen through them (a smooth thin wall hardly does).
    const Ray through{p + ray.direction * 1e-4,
                      (ray.direction - 0.6 * (n - hit.normal)).normalized()};
    const Hit behind = cast_ray(scene, through, 1e3, {}, false, hit.primitive);
    const Eigen::Vector3f back = shade(scene, through, behind, grid, shadows, depth + 1);
    colour = colour * (1.0f - 0.5f * t_eff) + back.cwiseProduct(m.albedo) * t_eff;
  }
  return colour;
}

}  // namespace osr::sim::detail
