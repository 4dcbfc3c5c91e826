#include "osr/sim/pedestrian_avoidance.hpp"

#include <algorithm>
#include <cmath>

namespace osr::sim {
namespace {

// The walk from t on continues at the current pace: fold what was walked since the anchor in.
void reanchor(Pedestrian& p, double t) {
  p.walked += p.pace * p.speed * (t - p.anchor_s);
  p.anchor_s = t;
}

// One step of a pedestrian at time t: the pace and sidestep for [t, t + kAvoidanceStepS).
void step_pedestrian(Pedestrian& p, const Obstacle& ob, double t) {
  reanchor(p, t);
  int dir = 1;
  const Eigen::Vector2d at = p.position(t, &dir);
  const Eigen::Vector2d rel = ob.centre - at;
  const double ahead = rel.y() * dir;  // along the walking direction (the path runs along ±y)
  const double lateral = rel.x();
  const double keep = passing_distance(ob);
  const double dt = kAvoidanceStepS;
  const bool coming = ahead > 0.0 && ahead < kLookAheadM;
  p.pace = 1.0;
  if (coming && std::abs(lateral) < keep) {
    // Step aside, away from the obstacle's centre; slow so as to reach the passing circle no
    // earlier than the sidestep is wide enough, and wait when already at it.
    const double side = lateral > 0.0 ? -1.0 : 1.0;
    const double need = keep - std::abs(lateral);
    p.sidestep += side * std::min(kSidestepSpeedM_S * dt, need);
    const double gap = ahead - std::sqrt(keep * keep - lateral * lateral);
    const double time_needed = need / kSidestepSpeedM_S;
    p.pace = gap <= 0.0 ? 0.0 : std::clamp(gap / (std::abs(p.speed) * time_needed), 0.0, 1.0);
    return;
  }
  if (p.sidestep == 0.0) return;
  // Back onto the path, unless that would bring them too near what is still ahead.
  const double back =
      p.sidestep - std::clamp(p.sidestep, -kReturnSpeedM_S * dt, kReturnSpeedM_S * dt);
  const double lateral_after = ob.centre.x() - (p.x + back);
  if (coming && std::abs(lateral_after) < keep) return;
  p.sidestep = back;
}

}  // namespace

double contact_distance(const Obstacle& ob) { return ob.radius + kPedestrianBodyRadiusM; }
double passing_distance(const Obstacle& ob) { return contact_distance(ob) + kPassingGapM; }

void walk_around_obstacle(Scene& scene, double t_s) {
  const Obstacle& ob = *scene.obstacle;
  scene.touching.resize(scene.pedestrians.size(), false);
  while (scene.walked_to_s + kAvoidanceStepS <= t_s + 1e-9) {
    const double t = scene.walked_to_s;
    for (std::size_t i = 0; i < scene.pedestrians.size(); ++i) {
      Pedestrian& p = scene.pedestrians[i];
      const double d = (p.position(t) - ob.centre).norm();
      const bool touching = d < contact_distance(ob);
      if (touching && !scene.touching[i])
        scene.contacts.push_back({static_cast<int>(i), t, d, ob.moving});
      scene.touching[i] = touching;
      if (ob.avoided) step_pedestrian(p, ob, t);
    }
    // Round to the step grid so that the times stay exact multiples.
    scene.walked_to_s = std::round((t + kAvoidanceStepS) / kAvoidanceStepS) * kAvoidanceStepS;
  }
}

}  // namespace osr::sim
