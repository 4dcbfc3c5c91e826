#include "osr/sim/lrf_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/lrf/tilt_assembly.hpp"
#include "osr/sim/detail/appearance.hpp"
#include "osr/sim/ray_cast.hpp"

namespace osr::sim {
namespace {

bool is_clear_pet(const Scene& scene, const Hit& hit) {
  if (hit.primitive < 0) return false;
  const Primitive& p = scene.primitives[static_cast<std::size_t>(hit.primitive)];
  if (p.surface != Surface::kLitter) return false;
  const LitterKind& k = litter_catalog()[static_cast<std::size_t>(p.kind)];
  if (k.transparency < 0.5f) return false;
  const double z = hit.local.z();
  if (z >= k.cap_z0) return false;
  if (k.label_z1 > k.label_z0 && z >= k.label_z0 && z <= k.label_z1) return false;
  return true;
}

// The primitives that can be hit: those whose bounding sphere reaches the scan plane (within
// range) at the line's middle tilt. Pedestrians get a margin for how far they walk during the
// scan, the plane one for the tilt's change within it.
std::vector<int> primitives_near_scan_plane(const Scene& scene,
                                            const geometry::HeadKinematics& kinematics,
                                            const ScanPose& pose, double max_range) {
  std::vector<int> candidates;
  geometry::MotorAngles mid = pose.start;
  mid.beta = 0.5 * (pose.start.beta + pose.tilt_end);
  const geometry::Transform w_from_l = pose.world_from_robot * kinematics.robot_from_lrf(mid);
  const Eigen::Vector3d o = w_from_l.translation();
  const Eigen::Vector3d n = w_from_l.linear().col(2);
  const double tilt_margin =
      (max_range + 0.5) * std::abs(std::sin(0.5 * (pose.tilt_end - pose.start.beta)));
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const double moving = i >= scene.first_dynamic ? 0.25 : 0.0;
    const Eigen::Vector3d d = p.bound_centre - o;
    const double r = p.bound_radius + moving + 1e-3;
    if (std::abs(n.dot(d)) <= r + tilt_margin && d.norm() - r <= max_range + 0.5)
      candidates.push_back(static_cast<int>(i));
  }
  return candidates;
}

// A line of `steps` steps with the head's angles and time of `pose`, every range 0.
SimulatedScanLine empty_line(const ScanPose& pose, int steps) {
  SimulatedScanLine out;
  out.line.time_s = pose.time_s;
  out.line.pan = pose.start.alpha;
  out.line.tilt_start = pose.start.beta;
  out.line.tilt_end = pose.tilt_end;
  out.line.roll = pose.start.gamma;
  out.line.ranges_mm.assign(static_cast<std::size_t>(steps), 0);
  out.truth.assign(static_cast<std::size_t>(steps), {});
  return out;
}

// What one step's beam footprint finds: the centre ray's hit, and the nearest and farthest
// range (m, infinity for none) of the centre and the two sub-beams beside it.
struct Footprint {
  Ray centre_ray;
  Hit hit;
  double r_lo = 0, r_hi = 0;
  bool edge = false;  // the sub-beams' ranges differ by more than edge_jump_m: a depth edge
};

// The last measured return, for the URG's repeated values.
struct LastReturn {
  int mm = -1;             // reported range, mm; -1 after a step without a return
  double true_range = -1;  // m
  std::uint32_t label = 0;
};

// One scan line step by step, through the URG-04LX error model (docs/sim.md): the beam
// footprint, clear PET, no return and grazing incidence, depth edges (black spots, mixed
// pixels), range noise (raised in the sun), repeated values, the range limits. The random
// draws are taken in that order, only where the model calls for them.
class ScanLineSimulator {
 public:
  ScanLineSimulator(Scene& scene, const geometry::HeadKinematics& kinematics,
                    const UrgParameters& urg, const UrgErrorModel& model, const ScanPose& pose,
                    std::mt19937_64& rng)
      : scene_(scene),
        kinematics_(kinematics),
        urg_(urg),
        model_(model),
        pose_(pose),
        rng_(rng),
        steps_(urg.last_step - urg.first_step + 1),
        step_dt_(urg.scan_period_s() / urg.angular_resolution),
        max_range_(urg.max_range_mm / 1000.0),
        reach_(max_range_ + 0.5),
        d_theta_(2.0 * 3.14159265358979323846 / urg.angular_resolution),
        sunny_(scene.lighting.sun > 0),
        candidates_(primitives_near_scan_plane(scene, kinematics, pose, max_range_)) {}

  // Step k of the line: its reported value and its truth. The pedestrians are posed at its
  // time every pose_interval_steps steps.
  void step(int k, std::uint16_t& value, StepTruth& truth) {
    const double t = pose_.time_s + k * step_dt_;
    if (!scene_.pedestrians.empty() && k % model_.pose_interval_steps == 0) scene_.set_time(t);
    const Footprint f = cast_footprint(world_from_lrf(k), urg_.step_angle(urg_.first_step + k));
    if (f.edge) truth.flags |= kStepEdge;
    Hit hit = f.hit;
    if (hit.hit() && is_clear_pet(scene_, hit) && !clear_pet_returns(f.centre_ray, hit, truth)) {
      return drop(value, truth, 1, kStepBlackSpot | kStepWeak);  // too weak
    }
    if (!hit.hit() || hit.t > max_range_) return drop(value, truth, 0, kStepNoReturn);
    const double cos_inc = std::abs(hit.normal.dot(f.centre_ray.direction));
    if (cos_inc < model_.grazing_cos) {
      return drop(value, truth, u01_(rng_) < 0.7 ? 1 : 2, kStepBlackSpot | kStepWeak);
    }
    double range = hit.t;
    std::uint32_t label = hit_label(scene_, hit);
    if (f.edge) {
      if (const auto black_spot = edge_black_spot()) {
        return drop(value, truth, *black_spot, kStepBlackSpot);
      }
      mix_edge(f, range, label, truth);
    }
    const double sigma = noise_sigma(f.centre_ray, hit, range, truth);
    const double measured = range + (sigma > 0 ? sigma * gauss_(rng_) : 0.0);
    long mm = std::lround(measured * 1000.0);
    if (repeats(range)) {
      mm = last_.mm;
      label = last_.label;
      range = last_.true_range;
      truth.flags = static_cast<std::uint8_t>((truth.flags & ~kStepMixed) | kStepRepeated);
    }
    if (mm < urg_.min_range_mm) return drop(value, truth, 19, kStepBlackSpot);  // not measurable
    if (mm > urg_.max_range_mm) return drop(value, truth, 0, kStepNoReturn);
    value = static_cast<std::uint16_t>(mm);
    truth.true_range_m = static_cast<float>(range);
    truth.label = label;
    last_ = {static_cast<int>(mm), range, label};
  }

  int steps() const { return steps_; }

 private:
  // Σw from Σl at step k: the tilt interpolated linearly over the line.
  geometry::Transform world_from_lrf(int k) const {
    geometry::MotorAngles angles = pose_.start;
    angles.beta = steps_ > 1
                      ? pose_.start.beta + (pose_.tilt_end - pose_.start.beta) * k / (steps_ - 1)
                      : pose_.start.beta;
    return pose_.world_from_robot * kinematics_.robot_from_lrf(angles);
  }

  // The beam at angle theta (rad, Σl) and, beam_half_width_steps to either side, two sub-beams
  // that find depth edges.
  Footprint cast_footprint(const geometry::Transform& world_from_lrf, double theta) const {
    const Eigen::Vector3d origin = world_from_lrf.translation();
    auto beam = [&](double a) {
      const Eigen::Vector3d d_l(std::cos(a), std::sin(a), 0.0);
      return Ray{origin, world_from_lrf.linear() * d_l};
    };
    Footprint f;
    f.centre_ray = beam(theta);
    f.hit = cast_ray(scene_, f.centre_ray, reach_, candidates_, true);
    f.r_lo = f.hit.hit() ? f.hit.t : std::numeric_limits<double>::infinity();
    f.r_hi = f.r_lo;
    if (model_.beam_half_width_steps > 0) {
      for (double side : {-1.0, 1.0}) {
        const Hit h = cast_ray(scene_, beam(theta + side * model_.beam_half_width_steps * d_theta_),
                               reach_, candidates_, true);
        const double r = h.hit() ? h.t : std::numeric_limits<double>::infinity();
        f.r_lo = std::min(f.r_lo, r);
        f.r_hi = std::max(f.r_hi, r);
      }
      f.edge = f.r_hi - f.r_lo > model_.edge_jump_m;
    }
    return f;
  }

  // Clear PET: the beam passes through (`hit` becomes what lies behind, at the summed range),
  // comes back too weak (false), or comes back with a range bias.
  bool clear_pet_returns(const Ray& centre_ray, Hit& hit, StepTruth& truth) {
    const double x = u01_(rng_);
    if (x < model_.pet_pass_probability) {
      const Ray through{centre_ray.origin + centre_ray.direction * (hit.t + 1e-4),
                        centre_ray.direction};
      const Hit behind = cast_ray(scene_, through, reach_, candidates_, true, hit.primitive);
      if (behind.hit()) {
        const double t_total = hit.t + 1e-4 + behind.t;
        hit = behind;
        hit.t = t_total;
      } else {
        hit = Hit{};
      }
      truth.flags |= kStepPetPass;
      return true;
    }
    if (x < model_.pet_pass_probability + model_.pet_weak_probability) return false;
    hit.t += model_.pet_range_bias_m;
    return true;
  }

  // At a depth edge: the value of a black spot (7, 6 or 0), or nullopt.
  std::optional<std::uint16_t> edge_black_spot() {
    const double x = u01_(rng_);
    if (!(x < model_.edge_black_spot_probability)) return std::nullopt;
    const double c = u01_(rng_);
    return static_cast<std::uint16_t>(c < 0.55 ? 7 : (c < 0.8 ? 6 : 0));
  }

  // At a depth edge with a far surface: perhaps a mixed pixel, a range between the near and the
  // far one and no label.
  void mix_edge(const Footprint& f, double& range, std::uint32_t& label, StepTruth& truth) {
    if (std::isfinite(f.r_hi) && u01_(rng_) < model_.mixed_pixel_probability) {
      const double w = u01_(rng_);
      range = f.r_lo + w * (f.r_hi - f.r_lo);
      label = kLabelNone;
      truth.flags |= kStepMixed;
    }
  }

  // m: the range noise σ at `range`, raised where the hit point lies in the sun.
  double noise_sigma(const Ray& centre_ray, const Hit& hit, double range, StepTruth& truth) const {
    double sigma = model_.sigma(range);
    if (sunny_ && model_.sunlight_noise_gain > 0 && hit.normal.dot(scene_.lighting.to_sun) > 0) {
      const Eigen::Vector3d p = centre_ray.origin + hit.t * centre_ray.direction;
      if (!any_hit(scene_, Ray{p + hit.normal * 1e-4, scene_.lighting.to_sun}, 1e3)) {
        sigma *= 1.0 + model_.sunlight_noise_gain;
        truth.flags |= kStepSunlit;
      }
    }
    return sigma;
  }

  // Whether the URG repeats the last value (a surface within repeat_max_jump_m of the last).
  bool repeats(double range) {
    return last_.mm >= urg_.min_range_mm && model_.repeat_probability > 0 &&
           std::abs(range - last_.true_range) < model_.repeat_max_jump_m &&
           u01_(rng_) < model_.repeat_probability;
  }

  // A step without a return: its value (0 none, 1–19 an error code) and flags.
  void drop(std::uint16_t& value, StepTruth& truth, int code, std::uint8_t flags) {
    value = static_cast<std::uint16_t>(code);
    truth.flags |= flags;
    last_.mm = -1;
  }

  Scene& scene_;
  const geometry::HeadKinematics& kinematics_;
  const UrgParameters& urg_;
  const UrgErrorModel& model_;
  const ScanPose& pose_;
  std::mt19937_64& rng_;
  std::uniform_real_distribution<double> u01_{0.0, 1.0};
  std::normal_distribution<double> gauss_{0.0, 1.0};
  const int steps_;
  const double step_dt_;    // s between steps
  const double max_range_;  // m
  const double reach_;      // m: how far rays are cast
  const double d_theta_;    // rad: the angular step
  const bool sunny_;
  const std::vector<int> candidates_;  // primitives_near_scan_plane
  LastReturn last_;
};

}  // namespace

UrgErrorModel UrgErrorModel::noise_free() {
  UrgErrorModel m;
  m.sigma_per_accuracy = 0.0;
  m.sunlight_noise_gain = 0.0;
  m.edge_black_spot_probability = 0.0;
  m.mixed_pixel_probability = 0.0;
  m.grazing_cos = 0.0;
  m.pet_pass_probability = 0.0;
  m.pet_weak_probability = 0.0;
  m.pet_range_bias_m = 0.0;
  m.repeat_probability = 0.0;
  m.pose_interval_steps = 1;
  return m;
}

double UrgErrorModel::sigma(double r) const {
  return sigma_per_accuracy * (r < 1.0 ? accuracy_near_m : accuracy_far_fraction * r);
}

std::string UrgErrorModel::validate() const {
  auto prob = [](double p) { return p >= 0 && p <= 1; };
  if (!(accuracy_near_m >= 0 && accuracy_far_fraction >= 0 && sigma_per_accuracy >= 0))
    return "accuracies and sigma_per_accuracy must be >= 0";
  if (!(sunlight_noise_gain >= 0)) return "sunlight_noise_gain must be >= 0";
  if (!(beam_half_width_steps >= 0 && beam_half_width_steps <= 2))
    return "beam_half_width_steps must be in [0, 2]";
  if (!(edge_jump_m > 0)) return "edge_jump_m must be > 0";
  if (!prob(edge_black_spot_probability) || !prob(mixed_pixel_probability) ||
      !prob(pet_pass_probability) || !prob(pet_weak_probability) || !prob(repeat_probability))
    return "probabilities must lie in [0, 1]";
  if (pet_pass_probability + pet_weak_probability > 1)
    return "pet_pass_probability + pet_weak_probability must be <= 1";
  if (!(grazing_cos >= 0 && grazing_cos < 1)) return "grazing_cos must be in [0, 1)";
  if (pose_interval_steps < 1) return "pose_interval_steps must be >= 1";
  return {};
}

SimulatedScanLine simulate_scan_line(Scene& scene, const geometry::HeadKinematics& kinematics,
                                     const UrgParameters& urg, const UrgErrorModel& model,
                                     const ScanPose& pose, std::mt19937_64& rng) {
  require_valid(model, "simulate_scan_line");
  require_valid(kinematics, "simulate_scan_line: kinematics");
  require_valid(urg, "simulate_scan_line: urg");
  ScanLineSimulator sim(scene, kinematics, urg, model, pose, rng);
  SimulatedScanLine out = empty_line(pose, sim.steps());
  for (int k = 0; k < sim.steps(); ++k) {
    sim.step(k, out.line.ranges_mm[static_cast<std::size_t>(k)],
             out.truth[static_cast<std::size_t>(k)]);
  }
  return out;
}

PointGrid truth_point_grid(const lrf::RawTiltScan& raw,
                           const std::vector<std::vector<StepTruth>>& truth,
                           const geometry::HeadKinematics& kinematics, const UrgParameters& urg) {
  // The points exactly as the pipeline assembles them from scan_raw.txt; the labels from the
  // ray caster's truth.
  PointGrid grid = lrf::assemble_tilt_scan(raw, kinematics, urg);
  grid.labels.assign(grid.points.size(), kLabelNone);
  for (int j = 0; j < grid.height && j < static_cast<int>(truth.size()); ++j) {
    const auto& line = truth[static_cast<std::size_t>(j)];
    for (int i = 0; i < grid.width && i < static_cast<int>(line.size()); ++i)
      if (grid.valid(i, j)) grid.labels[grid.index(i, j)] = line[static_cast<std::size_t>(i)].label;
  }
  return grid;
}

}  // namespace osr::sim
