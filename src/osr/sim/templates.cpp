#include "osr/sim/templates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/core/point_grid.hpp"
#include "osr/core/units.hpp"
#include "osr/geometry/rotation.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim {
namespace {

// Camera 0.4 m above the origin looking along +x, pitched down by θp (optical frame in Σw).
geometry::Transform world_from_camera(double height, double depression) {
  const Eigen::Matrix3d body = geometry::rotation_y(depression);
  return geometry::make_transform(body * geometry::body_from_optical(), {0.0, 0.0, height});
}

// The single-bottle scene: floor and one lying bottle where the optical axis meets the floor.
Scene bottle_scene(const Scene& base, int kind, double distance, double rotation) {
  Scene s = base;
  s.primitives.clear();
  s.litter.clear();
  s.pedestrians.clear();
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(kind)];
  LitterObject obj;
  obj.kind = kind;
  obj.axis_world = {std::cos(rotation), std::sin(rotation), 0.0};
  obj.base_world = Eigen::Vector3d(distance, 0.0, k.radius) - obj.axis_world * (k.length / 2);
  s.litter.push_back(obj);
  Primitive p;
  p.shape = Shape::kRevolution;
  p.surface = Surface::kLitter;
  p.kind = kind;
  const Eigen::Vector3d z = obj.axis_world;
  Eigen::Matrix3d r;
  r.col(2) = z;
  r.col(0) = Eigen::Vector3d::UnitZ().cross(z).normalized();
  r.col(1) = z.cross(r.col(0));
  p.world_from_local_rotation = r;
  p.world_from_local_translation = obj.base_world;
  p.label = kLabelObjectBase;
  p.owner = 0;
  p.update_bound();
  s.primitives.push_back(p);
  s.first_dynamic = s.primitives.size();
  return s;
}

// Normalised image extent [x0, x1, y0, y1] of the bottle seen from the camera.
Eigen::Vector4d normalised_extent(const Scene& s, const geometry::Transform& camera_from_world) {
  const Primitive& p = s.primitives.front();
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(p.kind)];
  Eigen::Vector4d e(1e9, -1e9, 1e9, -1e9);
  for (int i = 0; i <= 40; ++i) {
    const double z = k.length * i / 40;
    const double r = profile_radius(k, z);
    for (int j = 0; j < 36; ++j) {
      const double a = 2 * std::numbers::pi * j / 36;
      const Eigen::Vector3d w =
          p.world_from_local_rotation * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z) +
          p.world_from_local_translation;
      const Eigen::Vector3d c = camera_from_world * w;
      e[0] = std::min(e[0], c.x() / c.z());
      e[1] = std::max(e[1], c.x() / c.z());
      e[2] = std::min(e[2], c.y() / c.z());
      e[3] = std::max(e[3], c.y() / c.z());
    }
  }
  return e;
}

// Every kind, depression and rotation under one lighting, appended to `out`.
void render_lighting(const TemplateOptions& o, const Scene& base, const CameraOptions& co,
                     int rotations, double sun_azimuth_deg, std::vector<TemplateImage>& out) {
  for (int kind = 0; kind < kBottleKinds; ++kind) {
    for (std::size_t di = 0; di < o.depressions_deg.size(); ++di) {
      if (o.chapter_subset && static_cast<std::size_t>(kind / 3) != di) continue;
      const double dep = o.depressions_deg[di] * kDeg;
      const double distance = o.camera_height_m / std::tan(dep);
      const geometry::Transform w_from_c = world_from_camera(o.camera_height_m, dep);
      const geometry::Transform c_from_w = w_from_c.inverse();
      // One focal length for all rotations of this kind and depression.
      double f = o.focal_px;
      std::vector<Eigen::Vector4d> extents;
      for (int r = 0; r < rotations; ++r) {
        const Scene s = bottle_scene(base, kind, distance, r * o.rotation_step_deg * kDeg);
        const Eigen::Vector4d e = normalised_extent(s, c_from_w);
        extents.push_back(e);
        f = std::min({f, (o.width - 2.0 * o.margin_px) / (e[1] - e[0]),
                      (o.height - 2.0 * o.margin_px) / (e[3] - e[2])});
      }
      for (int r = 0; r < rotations; ++r) {
        const double rot = r * o.rotation_step_deg;
        const Scene s = bottle_scene(base, kind, distance, rot * kDeg);
        const Eigen::Vector4d& e = extents[static_cast<std::size_t>(r)];
        geometry::CameraIntrinsics in;
        in.width = o.width;
        in.height = o.height;
        in.scale_x = in.scale_y = f / in.focal_length;
        // The bottle's appearance centred on the image centre.
        in.cx = (o.width - 1) / 2.0 - f * (e[0] + e[1]) / 2;
        in.cy = (o.height - 1) / 2.0 - f * (e[2] + e[3]) / 2;
        const CameraRenderer renderer(in, co);
        RenderedImage img = renderer.render(s, w_from_c, o.seed * 100000 + out.size());
        const cv::Mat bottle = img.primitive == 0;  // the scene's only primitive
        if (!o.keep_ground) img.bgr.setTo(cv::Scalar::all(0), ~bottle);
        TemplateImage t;
        t.object_box = cv::boundingRect(bottle);
        char name[64];
        int n = std::snprintf(name, sizeof name, "k%02d_d%02d_r%03d", kind,
                              static_cast<int>(std::lround(o.depressions_deg[di])),
                              static_cast<int>(std::lround(rot)));
        if (!o.sun_azimuths_deg.empty())  // one set per sun: the azimuth tells them apart
          n += std::snprintf(name + n, sizeof name - n, "_a%+04d",
                             static_cast<int>(std::lround(sun_azimuth_deg)));
        std::snprintf(name + n, sizeof name - n, ".png");
        t.file_name = name;
        t.kind = kind;
        t.depression_deg = o.depressions_deg[di];
        t.rotation_deg = rot;
        t.focal_px = f;
        t.sun_azimuth_deg = sun_azimuth_deg;
        t.image = img.bgr;
        out.push_back(std::move(t));
      }
    }
  }
}

}  // namespace

std::string TemplateOptions::validate() const {
  if (width < 8 || height < 8 || width > 2000 || height > 2000) return "template size out of range";
  if (!(camera_height_m > 0)) return "camera_height_m must be > 0";
  if (depressions_deg.empty()) return "need at least one depression angle";
  for (double d : depressions_deg)
    if (!(d > 0 && d < 90)) return "depression angles must lie in (0, 90) degrees";
  if (!(rotation_step_deg > 0 && rotation_step_deg <= 360)) return "rotation_step_deg in (0, 360]";
  if (!(focal_px > 0)) return "focal_px must be > 0";
  if (margin_px < 0 || 2 * margin_px >= std::min(width, height)) return "margin_px too large";
  if (chapter_subset && depressions_deg.size() != 4)
    return "the chapter subset needs 4 depressions";
  if (!sun_azimuths_deg.empty() && !sunny) return "sun azimuths need sunny templates";
  if (!(sun_elevation_deg > 0 && sun_elevation_deg < 90))
    return "sun_elevation_deg must lie in (0, 90) degrees";
  return {};
}

std::vector<TemplateImage> render_templates(const TemplateOptions& o) {
  require_valid(o, "render_templates");
  SceneOptions so;
  so.bottles = so.cans = so.pedestrians = so.clutter = 0;
  so.ground = Ground::kAsphalt;
  so.light = o.sunny ? Light::kSunny : Light::kOvercast;
  Scene base = make_street_scene(o.seed, so);
  if (!o.sunny) base.lighting.sky = 1.0;
  CameraOptions co;
  co.threads = 1;
  const int rotations = static_cast<int>(std::lround(360.0 / o.rotation_step_deg));
  std::vector<TemplateImage> out;
  if (o.sun_azimuths_deg.empty()) {  // the scene's own light
    render_lighting(o, base, co, rotations, 0.0, out);
    return out;
  }
  for (double azimuth : o.sun_azimuths_deg) {  // validate(): these are sunny
    const double az = azimuth * kDeg, el = o.sun_elevation_deg * kDeg;
    base.lighting.to_sun = {std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el)};
    render_lighting(o, base, co, rotations, azimuth, out);
  }
  return out;
}

nlohmann::json templates_to_json(const TemplateOptions& o,
                                 const std::vector<TemplateImage>& images) {
  nlohmann::json j;
  j["width"] = o.width;
  j["height"] = o.height;
  j["camera_height_m"] = o.camera_height_m;
  j["background"] = o.keep_ground ? "floor" : "black";
  j["chapter_subset"] = o.chapter_subset;
  j["lighting"] = o.sunny ? "sunny" : "overcast";
  if (!o.sun_azimuths_deg.empty()) j["sun_elevation_deg"] = o.sun_elevation_deg;
  j["templates"] = nlohmann::json::array();
  for (const auto& t : images) {
    nlohmann::json e = {
        {"file", t.file_name},
        {"kind", t.kind},
        {"kind_name", litter_catalog()[static_cast<std::size_t>(t.kind)].name},
        {"depression_deg", t.depression_deg},
        {"rotation_deg", t.rotation_deg},
        {"focal_px", t.focal_px},
        {"object_box", {t.object_box.x, t.object_box.y, t.object_box.width, t.object_box.height}}};
    if (!o.sun_azimuths_deg.empty()) e["sun_azimuth_deg"] = t.sun_azimuth_deg;
    j["templates"].push_back(e);
  }
  return j;
}

}  // namespace osr::sim
