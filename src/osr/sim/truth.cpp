#include "osr/sim/truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/sim/ray_cast.hpp"

namespace osr::sim {
namespace {

std::optional<Box> project_box(const LitterKind& k, const Primitive& p, const LitterWear& wear,
                               const geometry::PinholeCamera& camera,
                               const geometry::Transform& camera_from_world) {
  const auto& in = camera.intrinsics();
  double umin = 1e18, umax = -1e18, vmin = 1e18, vmax = -1e18;
  const int levels = 48, around = 48;
  const double top = wear.cap_off ? k.cap_z0 : k.length;
  for (int i = 0; i <= levels; ++i) {
    const double z = top * i / levels;
    const double r = profile_radius(k, z);
    for (int j = 0; j < around; ++j) {
      const double a = 2 * std::numbers::pi * j / around;
      const Eigen::Vector3d local = wear.squash({r * std::cos(a), r * std::sin(a), z});
      const Eigen::Vector3d w =
          p.world_from_local_rotation * local + p.world_from_local_translation;
      const geometry::Projection pr = camera.project_unbounded(camera_from_world * w);
      if (!pr.ok()) continue;
      umin = std::min(umin, pr.pixel.x());
      umax = std::max(umax, pr.pixel.x());
      vmin = std::min(vmin, pr.pixel.y());
      vmax = std::max(vmax, pr.pixel.y());
    }
  }
  if (umin > umax) return std::nullopt;
  umin = std::max(umin, -0.5);
  vmin = std::max(vmin, -0.5);
  umax = std::min(umax, in.width - 0.5);
  vmax = std::min(vmax, in.height - 0.5);
  if (umin >= umax || vmin >= vmax) return std::nullopt;
  return Box{umin, vmin, umax - umin, vmax - vmin};
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json box_json(const std::optional<Box>& b) {
  if (!b) return nullptr;
  return {(*b)[0], (*b)[1], (*b)[2], (*b)[3]};
}

std::optional<Box> pixel_box(const cv::Mat& ids, const std::vector<int>& prims) {
  int umin = INT32_MAX, umax = -1, vmin = INT32_MAX, vmax = -1;
  for (int v = 0; v < ids.rows; ++v) {
    const int* row = ids.ptr<int>(v);
    for (int u = 0; u < ids.cols; ++u)
      if (std::find(prims.begin(), prims.end(), row[u]) != prims.end()) {
        umin = std::min(umin, u);
        umax = std::max(umax, u);
        vmin = std::min(vmin, v);
        vmax = std::max(vmax, v);
      }
  }
  if (umax < 0) return std::nullopt;
  return Box{umin - 0.5, vmin - 0.5, umax - umin + 1.0, vmax - vmin + 1.0};
}

// One of the head's cameras: its model and the world in its frame.
struct CameraView {
  geometry::PinholeCamera camera;
  geometry::Transform camera_from_world;
};

// The scene's settings, the head's angles and pulses, the robot's pose and the ground plane
// z_w = 0 in Σr (n·x = d); no objects or pedestrians yet.
SceneTruth truth_header(const Scene& scene, const geometry::HeadGeometry& head,
                        const geometry::MotorAngles& angles,
                        const geometry::Transform& world_from_robot) {
  SceneTruth t;
  t.seed = scene.seed;
  t.time_s = scene.time_s;
  t.angles = angles;
  t.pulses = head.kinematics.pulses_from_angles(angles);
  t.world_from_robot = world_from_robot;
  t.ground = to_string(scene.ground);
  t.lighting = to_string(scene.lighting.kind);
  const Eigen::Matrix3d r = world_from_robot.linear();
  const Eigen::Vector3d tr = world_from_robot.translation();
  t.floor_normal_robot = r.transpose() * Eigen::Vector3d::UnitZ();  // ground z_w = 0
  t.floor_offset_robot = 0.0 - Eigen::Vector3d::UnitZ().dot(tr);    // 0.0 −: no "-0" in JSON
  return t;
}

// Visible pixels per primitive (index = primitive id) in an image's primitive map.
std::vector<int> visible_pixel_counts(const cv::Mat& ids, std::size_t primitives) {
  std::vector<int> counts(primitives, 0);
  for (int v = 0; v < ids.rows; ++v)
    for (int u = 0; u < ids.cols; ++u) {
      const int id = ids.ptr<int>(v)[u];
      if (id >= 0) ++counts[static_cast<std::size_t>(id)];
    }
  return counts;
}

// The truth of the litter object whose body is primitive `p`: kind, class, pose in Σw and Σr,
// size, visible pixels, and its projected box in each image where any pixel of it shows.
ObjectTruth object_truth(const Scene& scene, const Primitive& p,
                         const geometry::Transform& robot_from_world, int visible_left,
                         int visible_right, const CameraView& left, const CameraView& right) {
  const LitterObject& obj = scene.litter[static_cast<std::size_t>(p.owner)];
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(obj.kind)];
  ObjectTruth o;
  o.index = p.owner;
  o.kind = obj.kind;
  o.kind_name = k.name;
  o.cls = k.cls;
  o.centre_world = obj.centre_world();
  o.axis_world = obj.axis_world;
  o.centre_robot = robot_from_world * o.centre_world;
  o.axis_robot = robot_from_world.linear() * o.axis_world;
  o.radius = k.radius;
  o.length = k.length;
  o.standing = obj.standing;
  o.wear = obj.wear;
  o.visible_pixels_left = visible_left;
  o.visible_pixels_right = visible_right;
  if (o.visible_pixels_left > 0)
    o.box_left = project_box(k, p, obj.wear, left.camera, left.camera_from_world);
  if (o.visible_pixels_right > 0)
    o.box_right = project_box(k, p, obj.wear, right.camera, right.camera_from_world);
  return o;
}

// Pedestrian `k`: where it stands at the scene's time, and the boxes of its pixels.
PedestrianTruth pedestrian_truth(const Scene& scene, std::size_t k, const StereoImages& images) {
  PedestrianTruth pt;
  pt.index = static_cast<int>(k);
  const Eigen::Vector2d xy = scene.pedestrians[k].position(scene.time_s);
  pt.position_world = {xy.x(), xy.y(), 0.0};
  std::vector<int> prims;
  for (std::size_t i = scene.first_dynamic; i < scene.primitives.size(); ++i)
    if (scene.primitives[i].owner == static_cast<int>(k)) prims.push_back(static_cast<int>(i));
  pt.box_left = pixel_box(images.left.primitive, prims);
  pt.box_right = pixel_box(images.right.primitive, prims);
  return pt;
}

}  // namespace

SceneTruth compute_truth(const Scene& scene, const geometry::HeadGeometry& head,
                         const geometry::MotorAngles& angles,
                         const geometry::Transform& world_from_robot, const StereoImages& images) {
  require_valid(head, "compute_truth");
  SceneTruth t = truth_header(scene, head, angles, world_from_robot);
  const geometry::Transform robot_from_world = world_from_robot.inverse();
  const CameraView left{geometry::PinholeCamera(head.left_intrinsics),
                        (world_from_robot * head.robot_from_left_camera(angles)).inverse()};
  const CameraView right{geometry::PinholeCamera(head.right_intrinsics),
                         (world_from_robot * head.robot_from_right_camera(angles)).inverse()};
  const std::size_t n = scene.primitives.size();
  const std::vector<int> count_left = visible_pixel_counts(images.left.primitive, n);
  const std::vector<int> count_right = visible_pixel_counts(images.right.primitive, n);
  for (std::size_t i = 0; i < n; ++i) {
    const Primitive& p = scene.primitives[i];
    if (p.shape != Shape::kRevolution) continue;
    t.objects.push_back(
        object_truth(scene, p, robot_from_world, count_left[i], count_right[i], left, right));
  }
  std::sort(t.objects.begin(), t.objects.end(),
            [](const ObjectTruth& a, const ObjectTruth& b) { return a.index < b.index; });
  for (std::size_t k = 0; k < scene.pedestrians.size(); ++k)
    t.pedestrians.push_back(pedestrian_truth(scene, k, images));
  return t;
}

nlohmann::json truth_to_json(const SceneTruth& t) {
  nlohmann::json j;
  j["scene"] = t.scene;
  j["seed"] = t.seed;
  j["time_s"] = t.time_s;
  j["frames"] = {{"robot", "Σr: x forward, y left, z up, on the ground under the pan axis"},
                 {"world", "Σw: x along the street, y left, z up, ground z = 0"}};
  j["head"] = {{"alpha", t.angles.alpha},
               {"beta", t.angles.beta},
               {"gamma", t.angles.gamma},
               {"alpha_deg", t.angles.alpha * 180 / std::numbers::pi},
               {"beta_deg", t.angles.beta * 180 / std::numbers::pi},
               {"gamma_deg", t.angles.gamma * 180 / std::numbers::pi},
               {"pulses", {t.pulses.pan, t.pulses.tilt, t.pulses.roll}}};
  const Eigen::Vector3d tr = t.world_from_robot.translation();
  const Eigen::Matrix3d r = t.world_from_robot.linear();
  j["robot_pose_world"] = {{"x", tr.x()}, {"y", tr.y()}, {"yaw", std::atan2(r(1, 0), r(0, 0))}};
  j["floor"] = {{"normal", vec(t.floor_normal_robot)}, {"offset", t.floor_offset_robot}};
  j["ground"] = t.ground;
  j["lighting"] = t.lighting;
  j["objects"] = nlohmann::json::array();
  for (const auto& o : t.objects) {
    j["objects"].push_back({{"label", kLabelObjectBase + o.index},
                            {"kind", o.kind_name},
                            {"kind_index", o.kind},
                            {"class", to_string(o.cls)},
                            {"center", vec(o.centre_robot)},
                            {"axis", vec(o.axis_robot)},
                            {"center_world", vec(o.centre_world)},
                            {"axis_world", vec(o.axis_world)},
                            {"radius", o.radius},
                            {"length", o.length},
                            {"pose", o.standing ? "standing" : "lying"},
                            {"box_left", box_json(o.box_left)},
                            {"box_right", box_json(o.box_right)},
                            {"visible_pixels_left", o.visible_pixels_left},
                            {"visible_pixels_right", o.visible_pixels_right}});
    if (!o.wear.plain())
      j["objects"].back()["wear"] = {{"crush", o.wear.crush},
                                     {"cap_off", o.wear.cap_off},
                                     {"dents", o.wear.dents},
                                     {"label_left", o.wear.label_left},
                                     {"dirt", o.wear.dirt}};
  }
  j["pedestrians"] = nlohmann::json::array();
  for (const auto& p : t.pedestrians)
    j["pedestrians"].push_back({{"position_world", vec(p.position_world)},
                                {"box_left", box_json(p.box_left)},
                                {"box_right", box_json(p.box_right)}});
  return j;
}

}  // namespace osr::sim
