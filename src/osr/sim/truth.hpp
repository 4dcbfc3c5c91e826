#pragma once
// Ground truth of a simulated capture (truth.json) and the quick-look picture
// (left | right | LRF points from above, coloured by label).

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/scene.hpp"

namespace osr::sim {

// [x, y, w, h] in pixels: x, y the top-left corner (continuous pixel coordinates, pixel centres
// at integers), w, h the extent.
using Box = std::array<double, 4>;

struct ObjectTruth {
  int index = 0;          // k: points of this object carry label 100 + k
  int kind = 0;           // index into litter_catalog()
  std::string kind_name;  // litter_catalog()[kind].name
  LitterClass cls = LitterClass::kBottle;
  Eigen::Vector3d centre_robot, axis_robot;  // Σr; centre = midpoint of the axis, axis base → cap
  Eigen::Vector3d centre_world, axis_world;  // Σw
  double radius = 0, length = 0;             // m, largest body radius, base to cap top
  bool standing = false;                     // pose: standing | lying
  LitterWear wear;                           // how it is worn (plain: as the catalogue's)
  // The projection of the whole object (its surface, occluded parts included) clipped to the
  // image; nullopt when none of its pixels is visible in that image.
  std::optional<Box> box_left, box_right;
  int visible_pixels_left = 0, visible_pixels_right = 0;  // pixels it is seen at
};

struct PedestrianTruth {
  int index = 0;
  Eigen::Vector3d position_world;          // Σw, on the ground
  std::optional<Box> box_left, box_right;  // visible pixels' bounding box, nullopt if unseen
};

struct SceneTruth {
  std::string scene = "street";
  std::uint64_t seed = 0;
  double time_s = 0;             // the images' time
  geometry::MotorAngles angles;  // the head's angles for the images
  geometry::MotorPulses pulses;
  geometry::Transform world_from_robot = geometry::Transform::Identity();
  Eigen::Vector3d floor_normal_robot = Eigen::Vector3d::UnitZ();  // Σr, unit; n·x = d
  double floor_offset_robot = 0;
  std::string ground, lighting;
  std::vector<ObjectTruth> objects;
  std::vector<PedestrianTruth> pedestrians;
};

// Truth for images rendered at `angles` with the robot at `world_from_robot`; `images` (the
// renderings with their primitive maps) decide visibility.
SceneTruth compute_truth(const Scene& scene, const geometry::HeadGeometry& head,
                         const geometry::MotorAngles& angles,
                         const geometry::Transform& world_from_robot, const StereoImages& images);

// truth.json (ALGORITHMS/issue format): head, floor, objects with kind, class, center, axis,
// center_world, axis_world, radius, length, pose, box_left, box_right (null if not visible).
nlohmann::json truth_to_json(const SceneTruth& truth);

}  // namespace osr::sim
