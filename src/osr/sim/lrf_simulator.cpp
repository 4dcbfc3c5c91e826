#include "osr/sim/lrf_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  const int steps = urg.last_step - urg.first_step + 1;
  SimulatedScanLine out;
  out.line.time_s = pose.time_s;
  out.line.pan = pose.start.alpha;
  out.line.tilt_start = pose.start.beta;
  out.line.tilt_end = pose.tilt_end;
  out.line.roll = pose.start.gamma;
  out.line.ranges_mm.assign(static_cast<std::size_t>(steps), 0);
  out.truth.assign(static_cast<std::size_t>(steps), {});
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double step_dt = urg.scan_period_s() / urg.angular_resolution;
  const double max_range = urg.max_range_mm / 1000.0;
  const double d_theta = 2.0 * 3.14159265358979323846 / urg.angular_resolution;
  const bool sunny = scene.lighting.sun > 0;
  // Only primitives whose bounding sphere reaches the scan plane (within range) can be hit;
  // pedestrians get a margin for how far they walk during the scan, the plane one for the
  // tilt's change within it.
  std::vector<int> candidates;
  {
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
  }
  int prev_mm = -1;
  double prev_true = -1;
  std::uint32_t prev_label = 0;
  for (int k = 0; k < steps; ++k) {
    const int step = urg.first_step + k;
    const double t = pose.time_s + k * step_dt;
    if (!scene.pedestrians.empty() && k % model.pose_interval_steps == 0) scene.set_time(t);
    geometry::MotorAngles angles = pose.start;
    angles.beta = steps > 1 ? pose.start.beta + (pose.tilt_end - pose.start.beta) * k / (steps - 1)
                            : pose.start.beta;
    const geometry::Transform world_from_lrf =
        pose.world_from_robot * kinematics.robot_from_lrf(angles);
    const Eigen::Vector3d origin = world_from_lrf.translation();
    const double theta = urg.step_angle(step);
    auto beam = [&](double a) {
      const Eigen::Vector3d d_l(std::cos(a), std::sin(a), 0.0);
      return Ray{origin, world_from_lrf.linear() * d_l};
    };
    const Ray centre_ray = beam(theta);
    Hit hit = cast_ray(scene, centre_ray, max_range + 0.5, candidates, true);
    StepTruth& truth = out.truth[static_cast<std::size_t>(k)];
    std::uint16_t& value = out.line.ranges_mm[static_cast<std::size_t>(k)];
    // The beam footprint: two sub-beams beside the centre find depth edges.
    double r_lo = hit.hit() ? hit.t : std::numeric_limits<double>::infinity();
    double r_hi = r_lo;
    bool edge = false;
    if (model.beam_half_width_steps > 0) {
      for (double side : {-1.0, 1.0}) {
        const Hit h = cast_ray(scene, beam(theta + side * model.beam_half_width_steps * d_theta),
                               max_range + 0.5, candidates, true);
        const double r = h.hit() ? h.t : std::numeric_limits<double>::infinity();
        r_lo = std::min(r_lo, r);
        r_hi = std::max(r_hi, r);
      }
      edge = r_hi - r_lo > model.edge_jump_m;
    }
    if (edge) truth.flags |= kStepEdge;
    // Clear PET: the beam may pass through or come back too weak.
    if (hit.hit() && is_clear_pet(scene, hit)) {
      const double x = u01(rng);
      if (x < model.pet_pass_probability) {
        const Ray through{centre_ray.origin + centre_ray.direction * (hit.t + 1e-4),
                          centre_ray.direction};
        const Hit behind =
            cast_ray(scene, through, max_range + 0.5, candidates, true, hit.primitive);
        if (behind.hit()) {
          const double t_total = hit.t + 1e-4 + behind.t;
          hit = behind;
          hit.t = t_total;
        } else {
          hit = Hit{};
        }
        truth.flags |= kStepPetPass;
      } else if (x < model.pet_pass_probability + model.pet_weak_probability) {
        value = 1;  // too weak
        truth.flags |= kStepBlackSpot | kStepWeak;
        prev_mm = -1;
        continue;
      } else {
        hit.t += model.pet_range_bias_m;
      }
    }
    if (!hit.hit() || hit.t > max_range) {
      value = 0;
      truth.flags |= kStepNoReturn;
      prev_mm = -1;
      continue;
    }
    const double cos_inc = std::abs(hit.normal.dot(centre_ray.direction));
    if (cos_inc < model.grazing_cos) {
      value = u01(rng) < 0.7 ? 1 : 2;
      truth.flags |= kStepBlackSpot | kStepWeak;
      prev_mm = -1;
      continue;
    }
    double range = hit.t;
    std::uint32_t label = hit_label(scene, hit);
    if (edge) {
      const double x = u01(rng);
      if (x < model.edge_black_spot_probability) {
        const double c = u01(rng);
        value = c < 0.55 ? 7 : (c < 0.8 ? 6 : 0);
        truth.flags |= kStepBlackSpot;
        prev_mm = -1;
        continue;
      }
      if (std::isfinite(r_hi) && u01(rng) < model.mixed_pixel_probability) {
        const double w = u01(rng);
        range = r_lo + w * (r_hi - r_lo);
        label = kLabelNone;
        truth.flags |= kStepMixed;
      }
    }
    double sigma = model.sigma(range);
    if (sunny && model.sunlight_noise_gain > 0 && hit.normal.dot(scene.lighting.to_sun) > 0) {
      const Eigen::Vector3d p = centre_ray.origin + hit.t * centre_ray.direction;
      if (!any_hit(scene, Ray{p + hit.normal * 1e-4, scene.lighting.to_sun}, 1e3)) {
        sigma *= 1.0 + model.sunlight_noise_gain;
        truth.flags |= kStepSunlit;
      }
    }
    double measured = range + (sigma > 0 ? sigma * gauss(rng) : 0.0);
    long mm = std::lround(measured * 1000.0);
    if (prev_mm >= urg.min_range_mm && model.repeat_probability > 0 &&
        std::abs(range - prev_true) < model.repeat_max_jump_m &&
        u01(rng) < model.repeat_probability) {
      mm = prev_mm;
      label = prev_label;
      range = prev_true;
      truth.flags = static_cast<std::uint8_t>((truth.flags & ~kStepMixed) | kStepRepeated);
    }
    if (mm < urg.min_range_mm) {
      value = 19;  // not measurable
      truth.flags |= kStepBlackSpot;
      prev_mm = -1;
      continue;
    }
    if (mm > urg.max_range_mm) {
      value = 0;
      truth.flags |= kStepNoReturn;
      prev_mm = -1;
      continue;
    }
    value = static_cast<std::uint16_t>(mm);
    truth.true_range_m = static_cast<float>(range);
    truth.label = label;
    prev_mm = static_cast<int>(mm);
    prev_true = range;
    prev_label = label;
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
