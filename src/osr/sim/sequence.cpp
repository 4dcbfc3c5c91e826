#include "osr/sim/sequence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "osr/core/error.hpp"
#include "osr/geometry/rotation.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::sim {

std::string SequenceOptions::validate() const {
  if (frames < 1) return "frames must be >= 1";
  if (!(frame_period_s > 0)) return "frame_period_s must be > 0";
  if (!(robot_speed >= 0)) return "robot_speed must be >= 0";
  if (!(stop_distance_m >= 0)) return "stop_distance_m must be >= 0";
  return {};
}

void run_sequence(Scene scene, const geometry::HeadGeometry& head, const SequenceOptions& o,
                  std::uint64_t seed, const std::function<void(const SequenceFrame&)>& on_frame) {
  require_valid(o, "run_sequence");
  // Target: the nearest litter object ahead.
  int target = -1;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < scene.litter.size(); ++k) {
    const Eigen::Vector3d c = scene.litter[k].centre_world();
    if (c.x() > 0 && c.head<2>().norm() < best) {
      best = c.head<2>().norm();
      target = static_cast<int>(k);
    }
  }
  Eigen::Vector2d goal(3.0, 0.0);
  if (target >= 0) goal = scene.litter[static_cast<std::size_t>(target)].centre_world().head<2>();
  const double yaw = std::atan2(goal.y(), goal.x());
  const double travel = std::max(0.0, goal.norm() - o.stop_distance_m);
  // Pedestrians cross the line of sight at times spread over the sequence, behind the target
  // and (the first) in front of it when there is room: moving occluders for the tracker.
  const double duration = o.frames * o.frame_period_s;
  for (std::size_t k = 0; k < scene.pedestrians.size(); ++k) {
    Pedestrian& p = scene.pedestrians[k];
    const double front = goal.norm() > 1.6 ? 0.5 * goal.norm() + 0.4 : goal.norm() + 0.8;
    p.x = k == 0 ? front : goal.norm() + 0.8 + 0.7 * static_cast<double>(k);
    const double t_cross = duration * static_cast<double>(k + 1) / (scene.pedestrians.size() + 1);
    const double y_line = p.x * std::tan(yaw);
    p.y0 = std::clamp(y_line - p.speed * t_cross, p.y_min, p.y_max);
  }
  scene.set_time(0.0);
  SimulatedHeadOptions ho;
  ho.seed = seed;
  ho.frame_period_s = o.frame_period_s;
  SimulatedHead sim(std::move(scene), head, {}, ho);
  if (!sim.move_to(o.angles))
    throw InvalidOptions("run_sequence: angles beyond the head's motor limits");
  const head::Duration start = sim.now();
  for (int f = 0; f < o.frames; ++f) {
    const double t = head::to_seconds(sim.now() - start);
    const double s = std::min(travel, o.robot_speed * t);
    sim.set_world_from_robot(geometry::make_transform(geometry::rotation_z(yaw),
                                                      {s * std::cos(yaw), s * std::sin(yaw), 0.0}));
    SequenceFrame frame;
    frame.index = f;
    frame.target = target;
    frame.frame = sim.grab_stereo();
    frame.truth = compute_truth(sim.scene(), head, frame.frame.angles, sim.world_from_robot(),
                                sim.last_render());
    on_frame(frame);
  }
}

}  // namespace osr::sim
