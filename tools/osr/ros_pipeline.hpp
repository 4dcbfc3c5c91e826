#pragma once
// `osr ros --pipeline`: the Fig. 3 pipeline on the head a node streams (ros/ros_node.hpp's
// NodeSession). The pipeline sees the observed head and a body only through their interfaces,
// so its lines, frames and moves are published as it takes them; each state change goes on
// /osr/state as a JSON line, and at the end of every state's work /osr/markers shows the
// detection, the pursued target and the bottles measured so far.

#include <string>

#include "osr/pipeline/pipeline.hpp"
#include "osr/ros/ros_node.hpp"

namespace osr::tools {

// {"state":"confirm","from":"search","outcome":"detected","kind":"transition",
//  "reason":"…","target":-1,"time_s":12.3}: the state the event leads to, and why.
std::string state_line(const pipeline::Event& event);
// The state a run starts in: {"state":"search","time_s":…}.
std::string start_line(pipeline::State state, double time_s);
// Whether /osr/state gets the event: a change of state or a safety stop/clear (a search view
// that came back empty stays in SEARCH and is not news).
bool is_state_change(const pipeline::Event& event);

// The markers at the end of a state's work, in Σr at the body's current odometry: every target
// measured and not collected (its posture moved from where it was measured), the pursued
// target's last known ground point, and in SEARCH the detection's ground point (the box centre
// at `target_height_m`, seen at the head's `angles`).
ros::MarkerSet stage_markers(const pipeline::StageView& view, const pipeline::PipelineRun& run,
                             const geometry::HeadGeometry& head,
                             const geometry::MotorAngles& angles, double target_height_m);

// Steps the pipeline on the session's head and `body` until it is done or the session says
// stop (or a signal interrupts a step), publishing as above, and each SCAN's tilt scan on
// /osr/cloud. Returns the run so far, sim_s the head's clock at the end.
pipeline::PipelineRun run_pipeline_on_node(ros::NodeSession& session, robot::RobotBody& body,
                                           pipeline::Methods methods,
                                           const pipeline::PipelineOptions& options);

}  // namespace osr::tools
