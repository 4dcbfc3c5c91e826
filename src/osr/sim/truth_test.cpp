#include "osr/sim/truth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "osr/geometry/rotation.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/ray_cast.hpp"
#include "osr/sim/sim_test_util.hpp"

namespace osr::sim {
namespace {

constexpr int kCan = 12;          // litter_catalog(): the aluminium can
constexpr int kBottle = 0;        // and the first bottle
constexpr double kExact = 1e-12;  // m or rad: a pose is only rotated and shifted
// px: the box is continuous, the rendered pixels are the centres that a ray hits, so their
// extents differ by up to one pixel at each edge; 0.2 px more for the box's sampling of the
// surface in rings of 48 points (chords inside the outline by 0.2 % of the radius).
constexpr double kBoxSlack = 1.2;

const geometry::MotorAngles kAngles{0.0, testing::kImageTilt, 0.0};

// A scene of the bare ground (with its texture, for the renderer) and litter placed by hand.
struct HandScene {
  Scene scene = make_named_scene("empty", 1);
  HandScene() {
    scene.primitives.clear();
    scene.litter.clear();
    scene.pedestrians.clear();
    scene.first_dynamic = 0;
  }
  // Adds litter object `owner` of `kind` with its base at `base_world`, standing up or lying
  // along `axis_world`; returns its primitive index.
  int add_litter(int owner, int kind, const Eigen::Vector3d& base_world,
                 const Eigen::Vector3d& axis_world) {
    if (static_cast<int>(scene.litter.size()) <= owner)
      scene.litter.resize(static_cast<std::size_t>(owner) + 1);
    LitterObject& obj = scene.litter[static_cast<std::size_t>(owner)];
    obj.kind = kind;
    obj.standing = axis_world.z() > 0.99;
    obj.base_world = base_world;
    obj.axis_world = axis_world.normalized();
    Primitive p;
    p.shape = Shape::kRevolution;
    p.surface = Surface::kLitter;
    p.kind = kind;
    Eigen::Matrix3d r;
    r.col(2) = obj.axis_world;
    r.col(0) = obj.axis_world.unitOrthogonal();
    r.col(1) = r.col(2).cross(r.col(0));
    p.world_from_local_rotation = r;
    p.world_from_local_translation = base_world;
    p.label = kLabelObjectBase + static_cast<std::uint32_t>(owner);
    p.owner = owner;
    p.update_bound();
    return push(p);
  }
  // A pedestrian standing still at (x, y); its body is one dynamic capsule.
  int add_pedestrian(double x, double y) {
    Pedestrian ped;
    ped.x = x;
    ped.y0 = y;
    ped.speed = 0.0;
    scene.pedestrians.push_back(ped);
    Primitive p;
    p.shape = Shape::kCapsule;
    p.surface = Surface::kCloth;
    p.world_from_local_translation = {x, y, 0.9};
    p.size = {0.2, 0.7, 0.0};
    p.label = kLabelPedestrian;
    p.owner = static_cast<int>(scene.pedestrians.size()) - 1;
    p.update_bound();
    scene.primitives.push_back(p);  // dynamic parts come last
    return static_cast<int>(scene.primitives.size()) - 1;
  }
  // Renders the scene (one thread, the robot at Σw's origin, the head at kAngles) into `images`
  // and returns its truth.
  SceneTruth capture(const geometry::HeadGeometry& head, StereoImages& images) const {
    CameraOptions o;
    o.threads = 1;
    images = render_stereo(scene, head, geometry::Transform::Identity(), kAngles, o, 1);
    return compute_truth(scene, head, kAngles, geometry::Transform::Identity(), images);
  }

 private:
  int push(const Primitive& p) {
    // Static primitives stay before the dynamic ones.
    scene.primitives.insert(scene.primitives.begin() + static_cast<long>(scene.first_dynamic), p);
    return static_cast<int>(scene.first_dynamic++);
  }
};

// Primitive maps of both images showing nothing (the truth reads only these).
StereoImages blank_maps(const geometry::HeadGeometry& head) {
  StereoImages im;
  for (const auto& [img, in] :
       {std::pair{&im.left, &head.left_intrinsics}, std::pair{&im.right, &head.right_intrinsics}}) {
    img->primitive = cv::Mat(in->height, in->width, CV_32S, cv::Scalar(kNoPrimitive));
    img->bgr = cv::Mat(in->height, in->width, CV_8UC3, cv::Scalar(0, 0, 0));
  }
  return im;
}

// Where the ray through `pixel` of the left camera meets the ground, in Σw (robot at the
// origin of Σw).
Eigen::Vector3d ground_seen_at(const geometry::HeadGeometry& head, const Eigen::Vector2d& pixel) {
  const geometry::Transform world_from_left = head.robot_from_left_camera(kAngles);
  const std::optional<Eigen::Vector3d> ray_camera =
      geometry::PinholeCamera(head.left_intrinsics).back_project(pixel);
  EXPECT_TRUE(ray_camera.has_value()) << "pixel " << pixel.transpose();
  const Eigen::Vector3d ray =
      world_from_left.linear() * ray_camera.value_or(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d origin = world_from_left.translation();
  return origin + ray * (-origin.z() / ray.z());
}

TEST(TruthTest, ObjectPosesAreGivenInTheRobotFrame) {
  HandScene s;
  s.add_litter(0, kCan, {3.0, 1.5, 0.0}, Eigen::Vector3d::UnitZ());
  const double r = litter_catalog()[kBottle].radius;
  s.add_litter(1, kBottle, {2.5, -0.5, r}, Eigen::Vector3d::UnitY());
  // The robot at (2, 1) in Σw, turned 90° left: Σr's x is Σw's y.
  const geometry::Transform world_from_robot =
      geometry::make_transform(geometry::rotation_z(std::numbers::pi / 2), {2.0, 1.0, 0.0});
  const geometry::HeadGeometry head = io::default_head_geometry();
  const SceneTruth t = compute_truth(s.scene, head, kAngles, world_from_robot, blank_maps(head));
  ASSERT_EQ(t.objects.size(), 2u);
  const ObjectTruth& can = t.objects[0];
  const LitterKind& can_kind = litter_catalog()[kCan];
  EXPECT_EQ(can.index, 0);
  EXPECT_EQ(can.kind, kCan);
  EXPECT_EQ(can.kind_name, can_kind.name);
  EXPECT_EQ(can.cls, LitterClass::kCan);
  EXPECT_TRUE(can.standing);
  EXPECT_DOUBLE_EQ(can.length, can_kind.length);
  EXPECT_DOUBLE_EQ(can.radius, can_kind.radius);
  // Centre = base + axis·length/2: (3, 1.5, L/2) in Σw is 0.5 m ahead of the robot (along
  // Σw's y) and 1 m to its right.
  EXPECT_TRUE(can.centre_world.isApprox(Eigen::Vector3d(3.0, 1.5, can_kind.length / 2), kExact));
  EXPECT_NEAR((can.centre_robot - Eigen::Vector3d(0.5, -1.0, can_kind.length / 2)).norm(), 0,
              kExact);
  EXPECT_NEAR((can.axis_robot - Eigen::Vector3d::UnitZ()).norm(), 0, kExact);
  const ObjectTruth& bottle = t.objects[1];
  EXPECT_EQ(bottle.cls, LitterClass::kBottle);
  EXPECT_FALSE(bottle.standing);
  // Lying along Σw's y, which is Σr's x.
  EXPECT_NEAR((bottle.axis_robot - Eigen::Vector3d::UnitX()).norm(), 0, kExact);
  const double half = litter_catalog()[kBottle].length / 2;
  EXPECT_NEAR((bottle.centre_robot - Eigen::Vector3d(-1.5 + half, -0.5, r)).norm(), 0, kExact);
}

TEST(TruthTest, FloorPlaneInTheRobotFrameHoldsEveryGroundPoint) {
  HandScene s;
  // The robot rolled by 0.1 rad and 0.2 m above the ground (a kerb).
  const geometry::Transform world_from_robot =
      geometry::make_transform(geometry::rotation_x(0.1), {0.3, -0.2, 0.2});
  const geometry::HeadGeometry head = io::default_head_geometry();
  const SceneTruth t = compute_truth(s.scene, head, kAngles, world_from_robot, blank_maps(head));
  EXPECT_NEAR(t.floor_normal_robot.norm(), 1.0, kExact);
  EXPECT_NEAR(t.floor_offset_robot, -0.2, kExact);
  const geometry::Transform robot_from_world = world_from_robot.inverse();
  for (const Eigen::Vector3d& ground :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(4, 2, 0), Eigen::Vector3d(-1, 7, 0)}) {
    const Eigen::Vector3d p_robot = robot_from_world * ground;
    EXPECT_NEAR(t.floor_normal_robot.dot(p_robot), t.floor_offset_robot, kExact);
  }
  // And a point 1 m up lies 1 m above it, on the normal's side.
  const Eigen::Vector3d up_robot = robot_from_world * Eigen::Vector3d(1, 1, 1);
  EXPECT_NEAR(t.floor_normal_robot.dot(up_robot) - t.floor_offset_robot, 1.0, kExact);
}

TEST(TruthTest, VisibilityAndBoxesComeFromThePixelsEachImageShows) {
  HandScene s;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const int seen =
      s.add_litter(0, kCan, ground_seen_at(head, {320, 240}), Eigen::Vector3d::UnitZ());
  s.add_litter(1, kCan, ground_seen_at(head, {160, 240}), Eigen::Vector3d::UnitZ());
  StereoImages im = blank_maps(head);
  im.left.primitive(cv::Rect(300, 200, 10, 5)).setTo(seen);  // 50 pixels, left image only
  const SceneTruth t = compute_truth(s.scene, head, kAngles, geometry::Transform::Identity(), im);
  ASSERT_EQ(t.objects.size(), 2u);
  EXPECT_EQ(t.objects[0].visible_pixels_left, 50);
  EXPECT_EQ(t.objects[0].visible_pixels_right, 0);
  ASSERT_TRUE(t.objects[0].box_left.has_value());
  EXPECT_FALSE(t.objects[0].box_right.has_value());  // in view, but not seen there
  // Object 1 lies in view of both cameras but no pixel shows it (it is hidden).
  EXPECT_EQ(t.objects[1].visible_pixels_left, 0);
  EXPECT_FALSE(t.objects[1].box_left.has_value());
  EXPECT_FALSE(t.objects[1].box_right.has_value());
  // The box of object 0 is its whole projection around the image centre, not the 50 pixels.
  const Box& b = *t.objects[0].box_left;
  EXPECT_LT(b[0], 320.0);
  EXPECT_GT(b[0] + b[2], 320.0);
  EXPECT_GT(b[2], 10.0);
}

// The box reaches the extent of the object's rendered pixels (`mask`, well in view).
void expect_box_is_pixel_extent(const std::optional<Box>& box, const cv::Mat& mask) {
  ASSERT_GT(cv::countNonZero(mask), 100) << "the object is in view";
  const cv::Rect r = cv::boundingRect(mask);  // pixel centres r.x … r.x + r.width − 1
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR((*box)[0], r.x, kBoxSlack);
  EXPECT_NEAR((*box)[1], r.y, kBoxSlack);
  EXPECT_NEAR((*box)[0] + (*box)[2], r.x + r.width - 1, kBoxSlack);
  EXPECT_NEAR((*box)[1] + (*box)[3], r.y + r.height - 1, kBoxSlack);
}

TEST(TruthTest, BoxOfAnUnoccludedObjectIsTheExtentOfItsRenderedPixels) {
  HandScene s;
  const geometry::HeadGeometry head = io::default_head_geometry();
  for (const auto& [kind, pixel, axis] :
       {std::tuple{kCan, Eigen::Vector2d(320, 240), Eigen::Vector3d(0, 0, 1)},
        std::tuple{kBottle, Eigen::Vector2d(200, 330), Eigen::Vector3d(1, 1, 0)}}) {
    s.scene.primitives.clear();
    s.scene.litter.clear();
    s.scene.first_dynamic = 0;
    const double lift = axis.z() > 0.99 ? 0.0 : litter_catalog()[kind].radius;
    Eigen::Vector3d base = ground_seen_at(head, pixel) + Eigen::Vector3d(0, 0, lift);
    base -= axis.normalized() * (axis.z() > 0.99 ? 0.0 : litter_catalog()[kind].length / 2);
    const int prim = s.add_litter(0, kind, base, axis);
    StereoImages im;
    const SceneTruth t = s.capture(head, im);
    ASSERT_EQ(t.objects.size(), 1u);
    for (const auto& [ids, box] : {std::pair{&im.left.primitive, t.objects[0].box_left},
                                   std::pair{&im.right.primitive, t.objects[0].box_right}}) {
      SCOPED_TRACE("kind " + std::to_string(kind));
      expect_box_is_pixel_extent(box, *ids == prim);
    }
  }
}

// A crushed bottle without its cap: the box follows the worn shape, not the catalogue's.
TEST(TruthTest, BoxOfAWornObjectIsTheExtentOfItsRenderedPixels) {
  HandScene s;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const LitterKind& k = litter_catalog()[kBottle];
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  const double crush = 0.45;
  Eigen::Vector3d base = ground_seen_at(head, Eigen::Vector2d(260, 300)) +
                         Eigen::Vector3d(0, 0, k.radius * crush) - axis * (k.length / 2);
  const int prim = s.add_litter(0, kBottle, base, axis);
  LitterWear& w = s.scene.litter[0].wear;
  w.crush = crush;
  const Eigen::Vector3d up =
      s.scene.primitives[static_cast<std::size_t>(prim)].world_from_local_rotation.transpose() *
      Eigen::Vector3d::UnitZ();
  w.crush_direction = up.head<2>().normalized();
  w.cap_off = true;
  StereoImages im;
  const SceneTruth t = s.capture(head, im);
  ASSERT_EQ(t.objects.size(), 1u);
  expect_box_is_pixel_extent(t.objects[0].box_left, im.left.primitive == prim);
  EXPECT_FALSE(t.objects[0].wear.plain());
  EXPECT_TRUE(truth_to_json(t)["objects"][0].contains("wear"));
}

TEST(TruthTest, BoxIsClippedToTheImageAndMissingBehindTheCamera) {
  HandScene s;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const int edge = s.add_litter(0, kCan, ground_seen_at(head, {0, 300}), Eigen::Vector3d::UnitZ());
  const int behind = s.add_litter(1, kCan, {-3.0, 0.0, 0.0}, Eigen::Vector3d::UnitZ());
  StereoImages im = blank_maps(head);
  im.left.primitive.at<int>(300, 0) = edge;
  im.left.primitive.at<int>(10, 10) = behind;  // said to be seen, yet it projects nowhere
  const SceneTruth t = compute_truth(s.scene, head, kAngles, geometry::Transform::Identity(), im);
  ASSERT_TRUE(t.objects[0].box_left.has_value());
  const Box& b = *t.objects[0].box_left;
  EXPECT_DOUBLE_EQ(b[0], -0.5);  // the image's left edge
  EXPECT_GT(b[2], 1.0);
  EXPECT_LE(b[1] + b[3], head.left_intrinsics.height - 0.5);
  EXPECT_EQ(t.objects[1].visible_pixels_left, 1);
  EXPECT_FALSE(t.objects[1].box_left.has_value());
}

TEST(TruthTest, PedestrianBoxIsTheBoundingBoxOfItsOwnPixels) {
  HandScene s;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const int can = s.add_litter(0, kCan, {2.0, 0.0, 0.0}, Eigen::Vector3d::UnitZ());
  const int body = s.add_pedestrian(3.0, 0.5);  // pedestrian 0, as the can is object 0
  StereoImages im = blank_maps(head);
  im.left.primitive(cv::Rect(100, 50, 10, 10)).setTo(body);
  im.left.primitive(cv::Rect(200, 80, 5, 10)).setTo(body);
  im.left.primitive(cv::Rect(400, 400, 5, 5)).setTo(can);  // owner 0 too, but static
  const SceneTruth t = compute_truth(s.scene, head, kAngles, geometry::Transform::Identity(), im);
  ASSERT_EQ(t.pedestrians.size(), 1u);
  const PedestrianTruth& p = t.pedestrians[0];
  EXPECT_EQ(p.index, 0);
  EXPECT_TRUE(p.position_world.isApprox(Eigen::Vector3d(3.0, 0.5, 0.0)));
  ASSERT_TRUE(p.box_left.has_value());
  // Pixels 100…204 × 50…89, their edges half a pixel beyond the centres.
  EXPECT_EQ(*p.box_left, (Box{99.5, 49.5, 105.0, 40.0}));
  EXPECT_FALSE(p.box_right.has_value());
}

TEST(TruthTest, ObjectsAreListedByIndexAndOnlyLitterCounts) {
  HandScene s;
  s.add_litter(1, kBottle, {2.0, 0.5, 0.0}, Eigen::Vector3d::UnitZ());
  s.add_litter(0, kCan, {2.0, -0.5, 0.0}, Eigen::Vector3d::UnitZ());
  Primitive kerb;  // not litter
  kerb.shape = Shape::kBox;
  kerb.size = {1, 0.1, 0.1};
  kerb.update_bound();
  s.scene.primitives.insert(s.scene.primitives.begin(), kerb);
  ++s.scene.first_dynamic;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const SceneTruth t =
      compute_truth(s.scene, head, kAngles, geometry::Transform::Identity(), blank_maps(head));
  ASSERT_EQ(t.objects.size(), 2u);
  EXPECT_EQ(t.objects[0].index, 0);
  EXPECT_EQ(t.objects[0].kind, kCan);
  EXPECT_EQ(t.objects[1].index, 1);
  EXPECT_EQ(t.objects[1].kind, kBottle);
}

TEST(TruthTest, JsonCarriesTheTruthInItsFields) {
  HandScene s;
  s.scene.seed = 42;
  s.scene.ground = Ground::kAsphalt;
  s.scene.lighting.kind = Light::kOvercast;
  const geometry::HeadGeometry head = io::default_head_geometry();
  const geometry::Transform world_from_robot =
      geometry::make_transform(geometry::rotation_z(0.3), {1.0, 2.0, 0.0});
  // In front of the robot where it stands, so that its box is in the image.
  const int can = s.add_litter(0, kCan, world_from_robot * ground_seen_at(head, {320, 240}),
                               Eigen::Vector3d::UnitZ());
  s.add_pedestrian(3.0, 0.5);
  StereoImages im = blank_maps(head);
  im.right.primitive(cv::Rect(300, 200, 4, 4)).setTo(can);
  const SceneTruth t = compute_truth(s.scene, head, kAngles, world_from_robot, im);
  // Through text and back, as truth.json is read.
  const nlohmann::json j = nlohmann::json::parse(truth_to_json(t).dump());
  EXPECT_EQ(j["seed"], 42);
  EXPECT_EQ(j["ground"], "asphalt");
  EXPECT_EQ(j["lighting"], "overcast");
  EXPECT_NEAR(j["head"]["beta_deg"].get<double>(), 25.0, 1e-5);  // kImageTilt is 25° to 1e-6°
  EXPECT_NEAR(j["robot_pose_world"]["yaw"].get<double>(), 0.3, kExact);
  EXPECT_EQ(j["robot_pose_world"]["x"], 1.0);
  EXPECT_NEAR(j["floor"]["offset"].get<double>(), 0.0, kExact);
  ASSERT_EQ(j["objects"].size(), 1u);
  const nlohmann::json& o = j["objects"][0];
  EXPECT_EQ(o["label"], static_cast<unsigned>(kLabelObjectBase));
  EXPECT_EQ(o["class"], "can");
  EXPECT_EQ(o["kind"], litter_catalog()[kCan].name);
  EXPECT_EQ(o["kind_index"], kCan);
  EXPECT_EQ(o["pose"], "standing");
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(o["center"][k].get<double>(), t.objects[0].centre_robot[k]);
    EXPECT_DOUBLE_EQ(o["axis_world"][k].get<double>(), t.objects[0].axis_world[k]);
  }
  EXPECT_TRUE(o["box_left"].is_null());
  ASSERT_EQ(o["box_right"].size(), 4u);
  EXPECT_DOUBLE_EQ(o["box_right"][2].get<double>(), (*t.objects[0].box_right)[2]);
  EXPECT_EQ(o["visible_pixels_right"], 16);
  ASSERT_EQ(j["pedestrians"].size(), 1u);
  EXPECT_EQ(j["pedestrians"][0]["position_world"][1], 0.5);
  EXPECT_TRUE(j["pedestrians"][0]["box_left"].is_null());
}

}  // namespace
}  // namespace osr::sim
