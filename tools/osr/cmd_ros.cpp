// osr ros | osr record: the head on ROS 1 topics, and into a bag (src/osr/ros, docs/ros.md).

#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "hardware_heads.hpp"
#include "head_options.hpp"
#include "osr/eval/pick_eval.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/output_path.hpp"
#include "osr/pipeline/stereo_check.hpp"
#include "osr/robot/body_frames.hpp"
#include "osr/ros/bag_record.hpp"
#include "osr/ros/ros_node.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/simulated_robot.hpp"
#include "pick_model.hpp"
#include "replay_body.hpp"
#include "ros_pipeline.hpp"

namespace osr::tools {
namespace {

// The head a ROS command runs on: the simulated street of a seed with the head of --config, or
// the real head of --config's hardware: section.
struct RosHeadOptions {
  HeadOptions head;
  std::string kind = "sim";
  std::uint64_t scene_seed = 1000;
  int lines = 40;
  bool json = false;

  void add_to(CLI::App& cmd) {
    head.add_to(cmd);
    cmd.add_option("--head", kind,
                   "sim (the simulated street) or hw (the devices of --config's hardware: section)")
        ->check(CLI::IsMember({"sim", "hw"}))
        ->capture_default_str();
    cmd.add_option("--scene", scene_seed, "seed of the simulated street")->capture_default_str();
    cmd.add_option("--lines", lines, "tilt-scan lines per sweep")
        ->check(CLI::Range(2, 1000))
        ->capture_default_str();
    cmd.add_flag("--json", json, "print the counts as JSON");
  }
  // The head, and where its robot stands in the world (the simulation knows; a real robot
  // without odometry stands at the world's origin).
  struct Opened {
    std::unique_ptr<osr::head::SensorHead> head;
    std::function<Eigen::Isometry3d()> world_from_robot;
    sim::SimulatedHead* sim = nullptr;  // the same head when simulated
  };
  Opened open() const {
    if (kind == "hw") return {open_hardware_head(head), {}};
    auto sim =
        std::make_unique<sim::SimulatedHead>(sim::make_street_scene(scene_seed), head.load_head());
    sim::SimulatedHead* view = sim.get();
    return {std::move(sim), [view] { return view->world_from_robot(); }, view};
  }
  // On the simulated street the OSR-02's arms stand in the simulated robot's rest posture, so
  // its hands and hand-eye cameras go on tf; a real head streams alone (no arm joints known).
  ros::StreamOptions stream() const {
    ros::StreamOptions s;
    s.sweep.lines = lines;
    if (kind == "sim") {
      const robot::RobotConfig robot;
      s.robot_frames = robot::body_frames(robot, sim::SimulatedRobot::rest_posture(robot.right_arm),
                                          sim::SimulatedRobot::rest_posture(robot.left_arm));
    }
    return s;
  }
};

nlohmann::json counts_json(const ros::StreamCounts& c) {
  return {
      {"scans", c.scans}, {"frames", c.frames}, {"clouds", c.clouds}, {"transforms", c.transforms}};
}

// `osr ros`'s own options.
struct NodeCommandOptions {
  double max_seconds = 0;
  bool pipeline = false;
  std::string model;
  bool no_wait = false;
};

// A session that also prints every /osr/state line on stderr (what the node is doing, for the
// one who started it).
class EchoedSession : public ros::NodeSession {
 public:
  explicit EchoedSession(ros::NodeSession& inner) : inner_(inner) {}
  osr::head::SensorHead& head() override { return inner_.head(); }
  bool keep_going() override { return inner_.keep_going(); }
  void publish_state(const std::string& text, double time_s) override {
    inner_.publish_state(text, time_s);  // first: it may end the work (NodeInterrupted)
    std::fprintf(stderr, "/osr/state %s\n", text.c_str());
  }
  void publish_markers(const ros::MarkerSet& markers, double time_s) override {
    inner_.publish_markers(markers, time_s);
  }
  void publish_cloud(const PointGrid& grid, double time_s) override {
    inner_.publish_cloud(grid, time_s);
  }

 private:
  ros::NodeSession& inner_;
};

// The Fig. 3 pipeline as the node's work: on the simulated street with the simulated OSR-02 (as
// `osr demo`), on a real head sensing only (as `osr demo --replay`: a body that refuses to
// move). Fills `summary` with what became of the targets.
ros::NodeWork pipeline_work(const RosHeadOptions& o, const NodeCommandOptions& n,
                            RosHeadOptions::Opened& opened, std::unique_ptr<robot::RobotBody>& body,
                            nlohmann::json& summary) {
  auto model = std::make_shared<PickModel>(pick_model(n.model));
  const robot::RobotConfig config;
  pipeline::PipelineOptions po = eval::PickOptions::default_pick_pipeline();
  po.scan_lines = o.lines;
  po.max_seconds = 3600.0;  // the node's own --max-seconds (wall) is the user's limit
  if (!opened.sim) {
    po.sensing_only = true;
    po.search_drives = 0;
  }
  const std::uint64_t seed = o.scene_seed;  // the robot's wheel slip, as osr demo's
  return [&opened, &body, &summary, model, config, po, seed](ros::NodeSession& node) {
    EchoedSession session(node);
    if (opened.sim) {
      sim::SimulatedRobotOptions ro;
      ro.seed = seed;
      body = std::make_unique<sim::SimulatedRobot>(*opened.sim, config, ro);
    } else {
      body = std::make_unique<ReplayBody>(config, *opened.head,
                                          "osr ros --head hw: the head only, no robot to move");
    }
    pipeline::Methods m;
    m.detect = eval::cascade_detector(model->model, eval::PickOptions{}.min_confidence);
    m.stereo = pipeline::stereo_check(opened.head->geometry());
    m.approach = pipeline::approach_law(config);
    m.grasp = pipeline::hand_eye_grasp();
    m.person_near = pipeline::person_check();
    const pipeline::PipelineRun run = run_pipeline_on_node(session, *body, std::move(m), po);
    int measured = 0, collected = 0;
    for (const pipeline::TargetRecord& t : run.targets) {
      measured += t.posture.has_value();
      collected += t.collected;
    }
    summary = {{"detector", model->name},     {"targets", run.targets.size()},
               {"measured", measured},        {"collected", collected},
               {"events", run.events.size()}, {"head_seconds", run.sim_s}};
  };
}

void run_ros(const RosHeadOptions& o, const NodeCommandOptions& n) {
  auto opened = o.open();
  ros::NodeOptions options;
  options.max_seconds = n.max_seconds;
  options.real_time = !n.no_wait;
  options.stream = o.stream();
  std::unique_ptr<robot::RobotBody> body;
  nlohmann::json summary;
  if (n.pipeline) {
    options.work = pipeline_work(o, n, opened, body, summary);
    if (opened.sim) {  // the arms move: tf asks the body
      const robot::RobotConfig config;
      options.body_frames = [&body, config] {
        if (!body) return std::vector<geometry::NamedFrame>{};
        return robot::body_frames(config, body->arm_joints(robot::Side::kRight),
                                  body->arm_joints(robot::Side::kLeft));
      };
    }
  }
  const ros::NodeReport r = ros::run_node(*opened.head, options, opened.world_from_robot);
  nlohmann::json j = counts_json(r.counts);
  j["wall_seconds"] = r.wall_seconds;
  j["interrupted"] = r.interrupted;
  if (n.pipeline) j["pipeline"] = summary;
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("osr ros: %d scans, %d stereo frames, %d clouds in %.1f s%s\n", r.counts.scans,
              r.counts.frames, r.counts.clouds, r.wall_seconds,
              r.interrupted ? " (interrupted)" : "");
  if (n.pipeline && !summary.empty())
    std::printf("pipeline: %d targets, %d measured, %d collected in %.1f s of head time\n",
                summary["targets"].get<int>(), summary["measured"].get<int>(),
                summary["collected"].get<int>(), summary["head_seconds"].get<double>());
}

void run_record(const RosHeadOptions& o, const std::string& out, double duration, bool force) {
  io::check_output_file(out, force, "--out");
  auto opened = o.open();
  ros::StreamOptions stream = o.stream();
  stream.duration_s = duration;
  const ros::RecordReport r = ros::record_bag(*opened.head, out, stream, opened.world_from_robot);
  nlohmann::json j = counts_json(r.counts);
  j["head_seconds"] = r.head_seconds;
  j["bag"] = out;
  if (o.json)
    std::printf("%s\n", j.dump(2).c_str());
  else
    std::printf("wrote %s: %.1f s of head time, %d scans, %d stereo frames, %d clouds\n",
                out.c_str(), r.head_seconds, r.counts.scans, r.counts.frames, r.counts.clouds);
}

}  // namespace

void add_ros_commands(CLI::App& app) {
  {
    auto o = std::make_shared<RosHeadOptions>();
    auto n = std::make_shared<NodeCommandOptions>();
    CLI::App* cmd =
        app.add_subcommand("ros", "Publish the head on ROS 1 topics (ROS_MASTER_URI) until SIGINT");
    o->add_to(*cmd);
    cmd->add_option("--max-seconds", n->max_seconds, "stop after this many wall seconds (0: never)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cmd->add_flag("--pipeline", n->pipeline,
                  "run the Fig. 3 pipeline on the head (sim: with the simulated robot; hw: "
                  "sensing only) and publish its states and markers; ends when it is done");
    cmd->add_option("--model", n->model,
                    std::string("with --pipeline: the cascade model (default: ") + kPickModelCache +
                        ", trained there once)");
    cmd->add_flag("--no-wait", n->no_wait,
                  "do not hold the simulated head back to the wall clock (as fast as it runs)");
    cmd->callback([o, n] {
      if (!n->pipeline && !n->model.empty())
        throw io::InputError("--model", n->model, "only with --pipeline");
      run_ros(*o, *n);
    });
  }
  {
    auto o = std::make_shared<RosHeadOptions>();
    auto out = std::make_shared<std::string>();
    auto duration = std::make_shared<double>(10.0);
    auto force = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "record", "Record the head's scans, clouds, images and tf into a ROS bag (no master)");
    o->add_to(*cmd);
    cmd->add_option("--out", *out, "the bag to write")->required();
    cmd->add_option("--duration", *duration, "head seconds to record (whole sweeps)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_flag("--force", *force, "replace the bag when it exists");
    cmd->callback([=] { run_record(*o, *out, *duration, *force); });
  }
}

}  // namespace osr::tools
