// osr demo: the robot cleaning the default simulated street (issue 14) — the Fig. 3 pipeline on
// the simulated OSR-02 and sensor head, a progress line per stage on stderr, a rear-monitor
// picture per stage, the scanned clouds, report.json and a summary table.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "commands.hpp"
#include "head_options.hpp"
#include "osr/cloud/scan_measurement.hpp"
#include "osr/draw/rear_monitor.hpp"
#include "osr/eval/pick_eval.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/io/ply.hpp"
#include "osr/pipeline/stereo_check.hpp"
#include "osr/pipeline/target_geometry.hpp"
#include "pick_model.hpp"
#include "replay_body.hpp"

#ifdef OSR_HAVE_ROS
#include "osr/ros/bag_head.hpp"
#endif

namespace osr::tools {
namespace {

struct DemoOptions {
  std::string scene = "default";
  std::string out_dir = "out/demo";
  double max_seconds = 900.0;
  std::string model;
  bool force = false;
  std::string replay;  // a bag from `osr record`: the sensing part on recorded data
  std::string config;  // the head config it was recorded with (empty: the default head)
  std::string lrf_search =
      pipeline::to_string(eval::PickOptions::default_pick_pipeline().lrf_search);
};

constexpr std::uint64_t kDefaultStreetSeed = 1;  // a tuning seed: the README's street

std::uint64_t demo_seed(const std::string& scene) {
  if (scene == "default") return kDefaultStreetSeed;
  try {
    std::size_t used = 0;
    const unsigned long long seed = std::stoull(scene, &used);
    if (used == scene.size()) return seed;
  } catch (const std::exception&) {
  }
  throw io::InputError("--scene", scene, "expected 'default' or a seed (a whole number)");
}

// Draws and writes what the demo shows of each stage.
class DemoRecorder {
 public:
  // `clock` names the head's time in the pictures ("simulated", "recorded").
  DemoRecorder(std::filesystem::path dir, const robot::RobotConfig& config,
               const char* clock = "simulated")
      : dir_(std::move(dir)),
        config_(config),
        clock_(clock),
        t0_(std::chrono::steady_clock::now()) {}

  void operator()(const pipeline::StageView& v) {
    if (v.target_index >= 0) targets_[v.target_index] = *v.target;
    const bool idle =
        v.state == pipeline::State::kSearch && v.outcome == pipeline::Outcome::kNothingFound;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::fprintf(stderr, "[%s %6.1f s | wall %5.1f s] %-8s %-17s target %d\n",
                 clock_ == std::string("simulated") ? "sim" : clock_, v.time_s, wall,
                 pipeline::to_string(v.state), pipeline::to_string(v.outcome), v.target_index);
    ++stage_;
    if (v.state == pipeline::State::kMeasure && v.grid && v.grid->size() > 0) {
      const std::string ply = (dir_ / ("scan_" + std::to_string(++scans_) + ".ply")).string();
      io::write_ply(ply, *v.grid,
                    v.labels && v.labels->size() == v.grid->size()
                        ? *v.labels
                        : std::vector<std::uint32_t>(v.grid->size(), 0));
    }
    if (idle && stage_ > 1) return;  // empty search views: no picture
    char name[64];
    std::snprintf(name, sizeof name, "monitor_%03d_%s.png", stage_, pipeline::to_string(v.state));
    io::write_image(draw::render_rear_monitor(monitor(v)), (dir_ / name).string());
    ++pictures_;
  }
  int pictures() const { return pictures_; }
  int scans() const { return scans_; }

 private:
  draw::RearMonitorInput monitor(const pipeline::StageView& v) const {
    draw::RearMonitorInput in;
    char text[160];
    std::snprintf(text, sizeof text, "%s -> %s", pipeline::to_string(v.state),
                  pipeline::to_string(v.outcome));
    in.title = text;
    int collected = 0;
    for (const auto& [i, t] : targets_) collected += t.collected;
    std::snprintf(text, sizeof text, "t = %.1f s %s   target %d   collected %d", v.time_s, clock_,
                  v.target_index, collected);
    in.detail = text;
    if (v.left) in.left = *v.left;
    in.box = v.box;
    in.tracking = v.state == pipeline::State::kTrack || v.state == pipeline::State::kConfirm;
    if (v.hand_eye) in.hand_eye = *v.hand_eye;
    if (v.grid)
      for (std::size_t i = 0; i < v.grid->size(); i += 2) {
        const Eigen::Vector3f& p = v.grid->points[i];
        if (!p.allFinite()) continue;
        const bool object =
            v.labels && i < v.labels->size() && (*v.labels)[i] >= cloud::kMeasuredObjectBase;
        (object ? in.object_points : in.scan_points).push_back(p.head<2>());
      }
    if (v.safety) {
      for (std::size_t i = 0; i < v.safety->range_m.size(); ++i) {
        const Eigen::Vector2d at = i < v.safety->origin_in_robot.size()
                                       ? v.safety->origin_in_robot[i]
                                       : config_.safety_scanner.position_in_robot;
        const double r = v.safety->range_m[i], b = v.safety->bearing_rad[i];
        if (std::isfinite(r))
          in.safety_points.emplace_back(at.x() + r * std::cos(b), at.y() + r * std::sin(b));
      }
    }
    in.grasp_position = config_.grasp_position;
    in.safety_distance_m = config_.safety_distance_m;
    if (v.target) {
      in.target = pipeline::robot_from_odom(v.odometry, v.target->centre_odom);
      in.current = v.target->centre_odom;
    }
    if (v.path)
      for (const robot::Pose2d& p : *v.path) in.path.push_back({p.x, p.y, p.theta});
    for (const auto& [i, t] : targets_) {
      if (t.collected)
        in.collected.push_back(t.centre_odom);
      else if (t.cause != pipeline::FailureCause::kNone)
        in.given_up.push_back(t.centre_odom);
    }
    return in;
  }

  std::filesystem::path dir_;
  robot::RobotConfig config_;
  const char* clock_;
  std::chrono::steady_clock::time_point t0_;
  std::map<int, pipeline::TargetRecord> targets_;
  int stage_ = 0, scans_ = 0, pictures_ = 0;
};

std::string cell(const std::optional<double>& v, const char* format) {
  if (!v) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, *v);
  return text;
}

void print_table(const eval::PickSceneResult& r) {
  std::printf(
      "\n  #  class   kind                  pose      collected  bin         grasps  pos err  yaw "
      "err  failure\n");
  for (const eval::PickItem& it : r.items)
    std::printf("  %-2d %-7s %-21s %-9s %-10s %-11s %6d  %7s  %7s  %s\n", it.object, it.cls.c_str(),
                it.kind.c_str(), it.standing ? "standing" : "lying", it.collected ? "yes" : "no",
                it.bin ? robot::to_string(*it.bin) : "-", it.grasp_attempts,
                cell(it.position_error_m ? std::optional<double>(*it.position_error_m * 1000)
                                         : std::nullopt,
                     "%.0f mm")
                    .c_str(),
                cell(it.yaw_error_deg, "%.1f°").c_str(),
                it.failure.empty() ? "" : it.failure.c_str());
  const eval::PickSummary& s = r.summary;
  std::printf(
      "\ncollected %d of %d (%.0f %%), grasp success %.2f (%d of %d), mis-sorted %d, "
      "safety stops %d (%d protective), pedestrian contacts %d (%d while moving)\n",
      s.collected, s.present, 100.0 * s.collected_ratio, s.grasp_success_rate, s.grasps_held,
      s.grasp_attempts, s.mis_sorted, s.safety_stops, s.protective_stops, s.pedestrian_contacts,
      s.contacts_while_moving);
  std::printf("%.1f s simulated (%.1f s per item collected), %.1f s wall, %d frames%s\n",
              s.sim_seconds, s.mean_seconds_per_item, s.wall_seconds, r.run.frames,
              r.run.time_limit ? "; stopped at the time limit" : "");
}

// The output folder with report.json checked (--force) and the last run's pictures removed;
// returns report.json's path.
std::string prepare_output(const DemoOptions& o) {
  const std::filesystem::path dir(o.out_dir);
  const std::string report_path = (dir / "report.json").string();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  io::check_output_file(report_path, o.force, "--out");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {  // last run's pictures
    const std::string name = entry.path().filename().string();
    if ((name.rfind("monitor_", 0) == 0 && entry.path().extension() == ".png") ||
        (name.rfind("scan_", 0) == 0 && entry.path().extension() == ".ply"))
      std::filesystem::remove(entry.path());
  }
  return report_path;
}

void run(const DemoOptions& o) {
  const std::uint64_t seed = demo_seed(o.scene);
  if (!(o.max_seconds > 0))
    throw io::InputError("--max-seconds", std::to_string(o.max_seconds), "must be > 0");
  const std::filesystem::path dir(o.out_dir);
  const std::string report_path = prepare_output(o);
  const PickModel model = pick_model(o.model);
  std::printf("osr demo: the simulated OSR-02 cleaning street %llu (detector %s)\n",
              static_cast<unsigned long long>(seed), model.name.c_str());
  eval::PickOptions po;
  po.max_seconds = o.max_seconds;
  po.pipeline.lrf_search = pipeline::lrf_search_from_string(o.lrf_search).value();
  DemoRecorder recorder(dir, robot::RobotConfig{});
  const eval::PickSceneResult r = eval::run_pick_scene(
      seed, model.model, po, [&](const pipeline::StageView& v) { recorder(v); });
  nlohmann::json j = eval::to_json(r);
  j["detector"] = model.name;
  io::write_file_atomically(report_path, j.dump(2) + "\n");
  print_table(r);
  std::printf("wrote %s, %d rear-monitor pictures and %d scans (PLY) in %s\n", report_path.c_str(),
              recorder.pictures(), recorder.scans(), o.out_dir.c_str());
}

#ifdef OSR_HAVE_ROS
nlohmann::json posture_json(const cloud::BottlePosture& b) {
  return {{"centre", {b.center.x(), b.center.y(), b.center.z()}},
          {"axis", {b.axis.x(), b.axis.y(), b.axis.z()}},
          {"radius_m", b.radius},
          {"length_m", b.length},
          {"standing", b.standing},
          {"yaw_deg", std::isfinite(b.yaw) ? nlohmann::json(b.yaw * 180.0 / M_PI) : nullptr}};
}

nlohmann::json replay_target_json(const pipeline::TargetRecord& t) {
  nlohmann::json j = {{"started_s", t.started_s},
                      {"ended_s", t.ended_s},
                      {"rescans", t.rescans},
                      {"measured", t.posture.has_value()},
                      {"approach_grasp_not_executed", t.not_executed},
                      {"failure", t.cause == pipeline::FailureCause::kNone
                                      ? nlohmann::json()
                                      : nlohmann::json(pipeline::to_string(t.cause))}};
  if (t.track_point)
    j["track_point"] = {t.track_point->x(), t.track_point->y(), t.track_point->z()};
  if (t.posture) j["posture"] = posture_json(*t.posture);
  return j;
}

// The pipeline's sensing part on a recorded bag: a BagHead, a body that refuses to move, and
// PipelineOptions::sensing_only, so every target ends when it is measured.
void run_replay(const DemoOptions& o) {
  HeadOptions head_options;
  head_options.config = o.config;
  ros::BagHead head(o.replay, head_options.load_head());
  const std::filesystem::path dir(o.out_dir);
  const std::string report_path = prepare_output(o);
  const PickModel model = pick_model(o.model);
  std::printf(
      "osr demo --replay: %s, %d stereo frames, %d sweeps of %d lines, %.1f s recorded "
      "(detector %s)\n",
      o.replay.c_str(), head.frame_count(), head.sweep_count(), head.sweep_lines(),
      head::to_seconds(head.duration()), model.name.c_str());
  std::fflush(stdout);  // before the progress lines on stderr
  const robot::RobotConfig robot_config;
  ReplayBody body(robot_config, head);
  pipeline::PipelineOptions po = eval::PickOptions::default_pick_pipeline();
  po.sensing_only = true;
  po.search_drives = 0;  // the recording cannot drive on
  // Every recorded frame may be a search view (the head's pans are the recording's); the
  // sweeps are the recorded ones.
  po.search_pans.assign(static_cast<std::size_t>(std::max(1, head.frame_count())), 0.0);
  po.search_tilts = {geometry::kStandardHeadAngles.beta};
  po.scan_lines = std::max(2, head.sweep_lines());
  po.max_seconds = std::min(o.max_seconds, head::to_seconds(head.duration()) + 1.0);
  pipeline::Methods methods;
  methods.detect = eval::cascade_detector(model.model, eval::PickOptions{}.min_confidence);
  methods.stereo = pipeline::stereo_check(head.geometry());
  methods.approach = pipeline::approach_law(robot_config);
  methods.grasp = pipeline::hand_eye_grasp();
  methods.person_near = pipeline::person_check();
  pipeline::Pipeline pipeline(head, body, methods, po);
  DemoRecorder recorder(dir, robot_config, "recorded");
  pipeline.set_observer([&](const pipeline::StageView& v) { recorder(v); });
  std::string ended = "the pipeline finished";
  const auto t0 = std::chrono::steady_clock::now();
  try {
    while (pipeline.step()) {
    }
  } catch (const ros::RecordingEnded& e) {
    ended = std::string("the recording ended during ") + pipeline::to_string(pipeline.state()) +
            " (" + e.what() + ")";
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const pipeline::PipelineRun& run = pipeline.result();

  nlohmann::json j;
  j["source"] = "replay";
  j["bag"] = o.replay;
  j["head_config"] = o.config.empty() ? "embedded default" : o.config;
  j["detector"] = model.name;
  j["note"] =
      "recorded data: search, confirm, track, scan and measure ran on the recording; approach, "
      "grasp, check and sort were not executed (a recording has no robot to move)";
  j["recording"] = {{"frames", head.frame_count()},
                    {"lines", head.line_count()},
                    {"sweeps", head.sweep_count()},
                    {"sweep_lines", head.sweep_lines()},
                    {"seconds", head::to_seconds(head.duration())},
                    {"origin_stamp_s", head.origin_stamp_s()}};
  j["ended"] = ended;
  j["head_commands_ignored"] = head.commands_ignored();
  j["body_refusals"] = body.refusals();
  nlohmann::json states = nlohmann::json::array(), stages = nlohmann::json::object(),
                 targets = nlohmann::json::array(), events = nlohmann::json::array();
  for (const pipeline::Event& e : run.events) {
    events.push_back(eval::to_json(e));
    const std::string to = pipeline::to_string(e.to);
    if (states.empty() || states.back() != to) states.push_back(to);
  }
  for (const auto& [state, t] : run.timing)
    stages[pipeline::to_string(state)] = {
        {"runs", t.runs}, {"wall_s", t.wall_s}, {"recorded_s", t.sim_s}};
  int measured = 0;
  for (const pipeline::TargetRecord& t : run.targets) {
    targets.push_back(replay_target_json(t));
    measured += t.posture.has_value();
  }
  j["states"] = states;
  j["stages"] = stages;
  j["frames"] = run.frames;
  j["targets"] = targets;
  j["measured"] = measured;
  j["wall_seconds"] = wall_s;
  j["events"] = events;
  io::write_file_atomically(report_path, j.dump(2) + "\n");
  std::printf(
      "%zu targets confirmed, %d measured (approach and grasp not executed: recorded "
      "data); %d frames; %s\n",
      run.targets.size(), measured, run.frames, ended.c_str());
  for (const pipeline::TargetRecord& t : run.targets)
    if (t.posture)
      std::printf("  target at (%.3f, %.3f) m Σr: %s, r = %.0f mm, l = %.0f mm\n",
                  t.posture->center.x(), t.posture->center.y(),
                  t.posture->standing ? "standing" : "lying", t.posture->radius * 1e3,
                  t.posture->length * 1e3);
  std::printf("wrote %s, %d rear-monitor pictures and %d scans (PLY) in %s\n", report_path.c_str(),
              recorder.pictures(), recorder.scans(), o.out_dir.c_str());
}
#else
void run_replay(const DemoOptions& o) {
  throw io::InputError("--replay", o.replay,
                       "this osr was built without ROS (OSR_WITH_ROS=OFF or ROS 1 not found): "
                       "it cannot read bags");
}
#endif

}  // namespace

void add_demo_command(CLI::App& app) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo", "The robot cleaning the default simulated street (the Fig. 3 pipeline)");
  cmd->add_option("--scene", o->scene, "'default' or a street seed")->capture_default_str();
  cmd->add_option("--out", o->out_dir, "folder for report.json, pictures and clouds")
      ->capture_default_str();
  cmd->add_option("--max-seconds", o->max_seconds, "simulated time limit, s")
      ->capture_default_str();
  add_pick_options(cmd, o->model, o->lrf_search);
  cmd->add_flag("--force", o->force, "replace report.json when it exists");
  cmd->add_option("--replay", o->replay,
                  "a bag from osr record: search, confirm, track, scan and measure on the "
                  "recorded data (no approach or grasp: a recording has no robot)");
  cmd->add_option("--config", o->config,
                  "with --replay: the head config the bag was recorded with (default: the "
                  "embedded head)");
  cmd->callback([o] {
    if (o->replay.empty() && !o->config.empty())
      throw io::InputError("--config", o->config,
                           "only with --replay (the simulated demo uses its own head)");
    if (!o->replay.empty())
      run_replay(*o);
    else
      run(*o);
  });
}

}  // namespace osr::tools
