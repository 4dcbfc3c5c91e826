#include "ros_pipeline.hpp"

#include <Eigen/Geometry>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "osr/pipeline/target_geometry.hpp"

namespace osr::tools {
namespace {

// The robot's frame at `pose` in the odometry frame.
Eigen::Isometry3d odom_from_robot_frame(const robot::Pose2d& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  return t;
}

std::string target_label(int index, const char* what) {
  char text[96];
  std::snprintf(text, sizeof text, "target %d: %s", index, what);
  return text;
}

}  // namespace

std::string state_line(const pipeline::Event& e) {
  const nlohmann::json j = {{"state", pipeline::to_string(e.to)},
                            {"from", pipeline::to_string(e.from)},
                            {"outcome", pipeline::to_string(e.outcome)},
                            {"kind", pipeline::to_string(e.kind)},
                            {"reason", e.reason},
                            {"target", e.target},
                            {"time_s", e.time_s}};
  return j.dump();
}

std::string start_line(pipeline::State state, double time_s) {
  return nlohmann::json{{"state", pipeline::to_string(state)}, {"time_s", time_s}}.dump();
}

bool is_state_change(const pipeline::Event& e) {
  return e.kind != pipeline::EventKind::kTransition || e.from != e.to;
}

ros::MarkerSet stage_markers(const pipeline::StageView& v, const pipeline::PipelineRun& run,
                             const geometry::HeadGeometry& head,
                             const geometry::MotorAngles& angles, double target_height_m) {
  ros::MarkerSet set;
  const Eigen::Isometry3d robot_from_odom = odom_from_robot_frame(v.odometry).inverse();
  for (std::size_t i = 0; i < run.targets.size(); ++i) {
    const pipeline::TargetRecord& t = run.targets[i];
    if (!t.posture || t.collected) continue;
    cloud::BottlePosture b = *t.posture;
    const Eigen::Isometry3d now_from_then =
        robot_from_odom * odom_from_robot_frame(t.measured_from);
    b.center = now_from_then * b.center;
    b.axis = now_from_then.linear() * b.axis;
    char what[64];
    std::snprintf(what, sizeof what, "%s r=%.0fmm l=%.0fmm", b.standing ? "standing" : "lying",
                  b.radius * 1e3, b.length * 1e3);
    set.bottles.push_back({b, target_label(static_cast<int>(i), what)});
  }
  if (v.target && v.target_index >= 0 && v.target->track_point && !v.target->collected &&
      v.target->cause == pipeline::FailureCause::kNone) {
    const Eigen::Vector2d p = pipeline::robot_from_odom(v.odometry, v.target->centre_odom);
    set.points.push_back({ros::MarkedPoint::Kind::kTarget,
                          {p.x(), p.y(), v.target->track_point->z()},
                          target_label(v.target_index, pipeline::to_string(v.state))});
  }
  if (v.state == pipeline::State::kSearch && v.box) {
    const Eigen::Vector2d centre(v.box->x + v.box->width / 2, v.box->y + v.box->height / 2);
    if (const auto p = pipeline::ground_point(head, angles, centre, target_height_m))
      set.points.push_back({ros::MarkedPoint::Kind::kDetection, *p, "detection"});
  }
  return set;
}

pipeline::PipelineRun run_pipeline_on_node(ros::NodeSession& session, robot::RobotBody& body,
                                           pipeline::Methods methods,
                                           const pipeline::PipelineOptions& options) {
  head::SensorHead& head = session.head();
  pipeline::Pipeline p(head, body, std::move(methods), options);
  session.publish_state(start_line(p.state(), head::to_seconds(head.now())),
                        head::to_seconds(head.now()));
  p.set_observer([&](const pipeline::StageView& v) {
    if (v.state == pipeline::State::kScan && v.grid && v.grid->size() > 0)
      session.publish_cloud(*v.grid, v.time_s);
    session.publish_markers(
        stage_markers(v, p.result(), head.geometry(), head.angles(), options.target_height_m),
        v.time_s);
  });
  std::size_t published = 0;
  const auto publish_events = [&] {
    const std::vector<pipeline::Event>& events = p.result().events;
    for (; published < events.size(); ++published)
      if (is_state_change(events[published]))
        session.publish_state(state_line(events[published]), events[published].time_s);
  };
  try {
    while (session.keep_going() && p.step()) publish_events();
    publish_events();
  } catch (const ros::NodeInterrupted&) {  // stopped mid-step: the run so far
  }
  pipeline::PipelineRun run = p.result();
  run.sim_s = head::to_seconds(head.now());
  return run;
}

}  // namespace osr::tools
