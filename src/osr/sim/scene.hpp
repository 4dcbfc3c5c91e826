#pragma once
// The simulated shopping street (Σw: x forward along the street, y left, z up, ground z = 0):
// paved or asphalt ground with texture and stains, a kerb, shop walls, leaves and paper,
// pedestrians that walk across, and the litter — bottles and cans lying at any yaw or standing.
// Everything is placed from a seed; the same seed gives the same scene.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "osr/sim/litter_catalog.hpp"
#include "osr/sim/litter_wear.hpp"

namespace osr::sim {

enum class Shape : std::uint8_t {
  kBox,         // local axis-aligned box, half sizes `size`
  kSphere,      // radius size.x()
  kCapsule,     // axis local z, radius size.x(), half length of the segment size.y()
  kRevolution,  // a litter kind's outline about local z, base at z = 0
};

enum class Surface : std::uint8_t {
  kFacade,     // shop fronts: windows, doors, signs (texture in the wall's x, z)
  kKerbStone,  // grey concrete
  kPaper,      // white/newsprint
  kLeaf,       // brown/green
  kCloth,      // a pedestrian's clothes (colour)
  kSkin,       // a pedestrian's head
  kLitter,     // a litter kind's body, label and cap (see LitterKind)
};

// One solid. Poses are world_from_local; `bound_*` is a sphere containing it (for culling).
struct Primitive {
  Shape shape = Shape::kBox;
  Surface surface = Surface::kKerbStone;
  Eigen::Matrix3d world_from_local_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d world_from_local_translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // m, see Shape
  Eigen::Vector3f colour{0.5f, 0.5f, 0.5f};        // linear RGB albedo
  int kind = -1;            // litter kind (kRevolution), shop index (kFacade)
  std::uint32_t label = 0;  // Label of its points
  int owner = -1;           // litter object index, pedestrian index, or -1
  Eigen::Vector3d bound_centre = Eigen::Vector3d::Zero();  // Σw
  double bound_radius = 0.0;                               // m

  // Recomputes the bounding sphere from shape, size and pose.
  void update_bound();
};

// Paving the street has, and the rough grounds of the real photos (SceneOptions::rough_ground).
enum class Ground { kTiles, kAsphalt, kSoil, kGravel };
enum class Light { kSunny, kOvercast };

// "tiles" | "asphalt" | "soil" | "gravel", "sunny" | "overcast".
const char* to_string(Ground g);
const char* to_string(Light l);

// Light of the scene, in linear radiometric units where 1 is the overcast sky's irradiance.
struct Lighting {
  Light kind = Light::kSunny;
  Eigen::Vector3d to_sun{-0.35, 0.55, 0.76};  // Σw, unit vector toward the sun
  double sun = 3.2;                           // direct sun irradiance (0: overcast)
  double sky = 0.55;                          // diffuse sky irradiance
  Eigen::Vector3f sun_colour{1.0f, 0.96f, 0.88f};
  Eigen::Vector3f sky_colour{0.80f, 0.88f, 1.0f};
};

// A litter object (bottle or can): the truth of truth.json's `objects`.
struct LitterObject {
  int kind = 0;                                           // index into litter_catalog()
  bool standing = false;                                  // pose: standing on its base or lying
  Eigen::Vector3d base_world = Eigen::Vector3d::Zero();   // Σw, centre of the base disc
  Eigen::Vector3d axis_world = Eigen::Vector3d::UnitZ();  // Σw, unit, base → cap
  double roll = 0.0;                     // rad, turn about its own axis (label print)
  LitterWear wear;                       // plain unless SceneOptions::worn_share draws it worn
  Eigen::Vector3d centre_world() const;  // midpoint of the axis segment
};

// A pedestrian walking to and fro across the street between y_min and y_max.
struct Pedestrian {
  double x = 3.0;                    // m, Σw, where the path crosses the street
  double y0 = 0.0;                   // m, position at t = 0
  double speed = 1.2;                // m/s, along ±y
  double y_min = -2.0, y_max = 2.5;  // m, the path's ends (turns back there)
  double height = 1.70;              // m
  Eigen::Vector3f shirt{0.3f, 0.3f, 0.5f}, trousers{0.1f, 0.1f, 0.15f}, skin{0.55f, 0.4f, 0.3f};
  // How the walk deviates from the plain to-and-fro when the scene has an obstacle
  // (pedestrian_avoidance.hpp): from anchor_s on the walker goes at pace × speed, `walked`
  // metres (signed like speed) past the plain walk's start, `sidestep` m off the path along x.
  double anchor_s = 0.0, walked = 0.0, pace = 1.0, sidestep = 0.0;
  // Position (x, y) at time t and the walking direction (+1 or −1 along y).
  Eigen::Vector2d position(double t_s, int* direction = nullptr) const;
};

// Something on the street the pedestrians walk around as people do (the robot's body): a
// circle in Σw. `moving` tells the contact record whether it was moving at the time.
struct Obstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.45;  // m
  bool moving = false;
  bool avoided = true;  // false: the pedestrians walk their plain paths (contacts still recorded)
};

// A pedestrian's body touching the obstacle (the moment it began).
struct ObstacleContact {
  int pedestrian = -1;
  double time_s = 0.0;
  double distance_m = 0.0;  // between the pedestrian's centre and the obstacle's
  bool obstacle_moving = false;
};

struct SceneOptions {
  int bottles = 6;                  // plastic bottles in the scene
  int cans = 2;                     // cans in the scene
  int pedestrians = 2;              // pedestrians crossing
  int clutter = 30;                 // leaves and paper pieces
  double litter_near_m = 0.6;       // m, litter lies between these distances ahead of Σw's origin
  double litter_far_m = 2.6;        // m
  double litter_half_angle = 0.50;  // rad, bearing window of the litter about +x
  double standing_fraction = 0.2;   // share of litter standing upright
  double wall_left_y = 2.8;         // m, the shop fronts (y of the wall face)
  double kerb_right_y = -1.9;       // m, the kerb's inner face
  double street_end_x = 12.0;       // m, the building closing the street
  std::optional<Ground> ground;     // unset: chosen by the seed
  std::optional<Light> light;       // unset: chosen by the seed
  // Toward the real photos: this share of the litter is worn (litter_wear.hpp), and with
  // rough_ground half the streets (by the seed) have soil or gravel with grass edges instead
  // of their paving. Both are drawn from a stream of their own: the rest of the scene (layout,
  // light, clutter) is the same as without them.
  double worn_share = 0.0;
  bool rough_ground = false;
  std::string validate() const;
};

struct Scene {
  std::uint64_t seed = 0;
  Ground ground = Ground::kTiles;
  Lighting lighting;
  double time_s = 0.0;                // the time the dynamic parts are posed at
  std::vector<Primitive> primitives;  // static first, pedestrians' parts last
  std::size_t first_dynamic = 0;      // index of the first pedestrian primitive
  std::vector<LitterObject> litter;   // label of object k = kLabelObjectBase + k
  std::vector<Pedestrian> pedestrians;
  // Ground appearance (Σw): tile size, base albedo, stains as (x, y, radius, darkening).
  double tile_size = 0.30;  // m
  Eigen::Vector3f ground_colour{0.42f, 0.40f, 0.37f};
  std::vector<Eigen::Vector4d> stains;
  std::vector<float> noise;  // kNoiseSize² smooth value noise in [−1, 1], wraps
  static constexpr int kNoiseSize = 256;
  double wall_left_y = 2.8;    // m, copied from the options (shop fronts)
  double kerb_right_y = -1.9;  // m, copied from the options (road beyond it)
  // Unset: the pedestrians walk their plain paths (a pure function of time). Set: set_time
  // walks them forward in steps of pedestrian_avoidance.hpp, around it, and records contacts.
  std::optional<Obstacle> obstacle;
  double walked_to_s = 0.0;  // the time the avoiding walk has been stepped to
  std::vector<ObstacleContact> contacts;
  std::vector<bool> touching;  // per pedestrian: in contact at walked_to_s
  // Poses the pedestrians at time t (s): moves only the dynamic primitives.
  void set_time(double t_s);
};

// The default street scene from a seed. Throws osr::InvalidOptions on invalid options.
Scene make_street_scene(std::uint64_t seed, const SceneOptions& options = {});

// The names `osr sim scene --scene` accepts: "street" (seed-chosen ground and light),
// "street-sunny", "street-overcast", "plane-cylinder" (floor and one standing can: the
// ALGORITHMS.md §5.4.3 check scene), "empty" (floor, kerb and walls only).
const std::vector<std::string>& scene_names();
// nullopt-like: throws osr::InvalidOptions("unknown scene 'x' (known: …)"). The street scenes
// take SceneOptions' worn_share and rough_ground.
Scene make_named_scene(const std::string& name, std::uint64_t seed, double worn_share = 0.0,
                       bool rough_ground = false);

// The wear of litter primitive `p` (Shape::kRevolution); nullptr when it is plain.
const LitterWear* worn_litter(const Scene& scene, const Primitive& p);

// The primitive that carries litter object k.
const Primitive* litter_primitive(const Scene& scene, int k);

}  // namespace osr::sim
