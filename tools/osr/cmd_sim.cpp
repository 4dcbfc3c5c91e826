// osr sim scene | templates | sequence: datasets from the simulated head and street, with
// ground truth (see README.md and src/osr/sim/).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "head_options.hpp"
#include "osr/core/units.hpp"
#include "osr/draw/quicklook.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/scan_raw.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/sequence.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/sim/templates.hpp"
#include "osr/sim/truth.hpp"
#include "street_look_options.hpp"

namespace osr::tools {
namespace {

namespace fs = std::filesystem;

// Creates `dir` and checks that none of `names` exists there unless `force`.
void prepare_out_dir(const std::string& dir, const std::vector<std::string>& names, bool force) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw io::InputError(dir, "",
                         "cannot create the output folder" + (ec ? ": " + ec.message() : ""));
  if (!force)
    for (const auto& n : names)
      if (fs::exists(fs::path(dir) / n))
        throw io::InputError(dir, "", "already holds " + n + "; pass --force to overwrite");
  const fs::path probe = fs::path(dir) / ".osr_write_test";
  {
    std::ofstream f(probe);
    if (!f) throw io::InputError(dir, "", "the output folder cannot be written");
  }
  fs::remove(probe, ec);
}

void write_png(const fs::path& path, const cv::Mat& image) {
  io::write_image(image, path.string());
}

void write_text(const fs::path& path, const std::string& text) {
  io::write_file_atomically(path.string(), text);
}

geometry::MotorAngles image_angles(const HeadOptions& h, const geometry::HeadGeometry& head) {
  if (h.angles_deg.empty() && h.pulses.empty()) return geometry::kStandardHeadAngles;
  return h.angles(head);
}

struct SceneCmd {
  HeadOptions head;
  std::string scene = "street";
  std::uint64_t seed = 1;
  double worn_share = 0.0;
  bool rough_ground = false;
  std::string out;
  bool force = false;
  double tilt_from_deg = 0, tilt_to_deg = 40;
  int lines = 100;
  bool noise_free = false;
  bool json = false;
};

void run_scene(const SceneCmd& o) {
  const geometry::HeadGeometry geo = o.head.load_head();
  const geometry::MotorAngles angles = image_angles(o.head, geo);
  sim::Scene scene;
  try {
    scene = sim::make_named_scene(o.scene, o.seed, o.worn_share, o.rough_ground);
  } catch (const osr::InvalidOptions& e) {
    throw io::InputError("--scene", o.scene, e.what());
  }
  head::TiltSweep sweep{o.tilt_from_deg * kDeg, o.tilt_to_deg * kDeg, o.lines};
  if (auto why = sweep.validate(); !why.empty()) throw io::InputError("--lines/--tilt", "", why);
  if (!geo.kinematics.within_limits({angles.alpha, sweep.beta_start, angles.gamma}) ||
      !geo.kinematics.within_limits({angles.alpha, sweep.beta_end, angles.gamma}))
    throw io::InputError("--tilt", "", "the sweep leaves the tilt motor's limits");
  const std::vector<std::string> files = {"left.png",     "right.png",  "scan.pcd",
                                          "scan_raw.txt", "truth.json", "quicklook.png"};
  prepare_out_dir(o.out, files, o.force);
  sim::SimulatedHeadOptions ho;
  ho.seed = o.seed;
  if (o.noise_free) ho.urg_model = sim::UrgErrorModel::noise_free();
  sim::SimulatedHead head(std::move(scene), geo, {}, ho);
  if (!head.move_to(angles)) throw io::InputError("--angles", "", "beyond the motor limits");
  const head::StereoFrame frame = head.grab_stereo();
  sim::SceneTruth truth = sim::compute_truth(head.scene(), geo, frame.angles,
                                             head.world_from_robot(), head.last_render());
  truth.scene = o.scene;
  const sim::SimulatedTiltScan scan = sim::simulate_tilt_scan(head, sweep);
  const fs::path dir(o.out);
  write_png(dir / "left.png", frame.left);
  write_png(dir / "right.png", frame.right);
  io::write_pcd((dir / "scan.pcd").string(), scan.grid, io::PcdEncoding::kBinaryCompressed);
  io::write_scan_raw((dir / "scan_raw.txt").string(), scan.raw);
  write_text(dir / "truth.json", sim::truth_to_json(truth).dump(2) + "\n");
  write_png(dir / "quicklook.png", draw::quicklook(frame.left, frame.right, scan.grid, truth));
  int visible = 0;
  for (const auto& ob : truth.objects) visible += ob.box_left ? 1 : 0;
  if (o.json) {
    nlohmann::json j = {{"out", o.out},
                        {"scene", o.scene},
                        {"seed", o.seed},
                        {"objects", truth.objects.size()},
                        {"objects_in_left", visible},
                        {"scan_points", scan.grid.count_valid()},
                        {"scan_size", {scan.grid.width, scan.grid.height}},
                        {"sim_time_s", head::to_seconds(head.now())}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("scene %s seed %llu (%s, %s): %zu litter objects, %d in the left image\n",
                o.scene.c_str(), static_cast<unsigned long long>(o.seed), truth.ground.c_str(),
                truth.lighting.c_str(), truth.objects.size(), visible);
    std::printf("tilt scan %d x %d, %zu points, %.1f s of head time\n", scan.grid.width,
                scan.grid.height, scan.grid.count_valid(), head::to_seconds(head.now()));
    std::printf("wrote %s/{left.png,right.png,scan.pcd,scan_raw.txt,truth.json,quicklook.png}\n",
                o.out.c_str());
  }
}

struct TemplatesCmd {
  std::string out;
  bool force = false;
  bool chapter_432 = false;
  bool sunny = false;
  std::vector<double> sun_azimuths;
  bool ground = false;
  bool json = false;
};

void run_templates(const TemplatesCmd& o) {
  sim::TemplateOptions t;
  t.chapter_subset = o.chapter_432;
  t.sunny = o.sunny;
  t.sun_azimuths_deg = o.sun_azimuths;
  t.keep_ground = o.ground;
  const std::vector<sim::TemplateImage> images = sim::render_templates(t);
  std::vector<std::string> names = {"templates.json"};
  for (const auto& im : images) names.push_back(im.file_name);
  prepare_out_dir(o.out, names, o.force);
  nlohmann::json index = sim::templates_to_json(t, images);
  for (const auto& im : images) write_png(fs::path(o.out) / im.file_name, im.image);
  write_text(fs::path(o.out) / "templates.json", index.dump(2) + "\n");
  if (o.json) {
    std::printf("%s\n",
                nlohmann::json({{"out", o.out}, {"templates", images.size()}}).dump(2).c_str());
  } else {
    std::printf("wrote %zu templates (%dx%d) and templates.json to %s\n", images.size(), t.width,
                t.height, o.out.c_str());
  }
}

struct SequenceCmd {
  HeadOptions head;
  std::string scene = "street";
  std::uint64_t seed = 1;
  int frames = 30;
  std::string out;
  bool force = false;
  bool json = false;
};

void run_sequence(const SequenceCmd& o) {
  if (o.frames < 1) throw io::InputError("--frames", "", "must be >= 1");
  const geometry::HeadGeometry geo = o.head.load_head();
  sim::SequenceOptions so;
  so.frames = o.frames;
  so.angles = image_angles(o.head, geo);
  sim::Scene scene;
  try {
    scene = sim::make_named_scene(o.scene, o.seed);
  } catch (const osr::InvalidOptions& e) {
    throw io::InputError("--scene", o.scene, e.what());
  }
  std::vector<std::string> names = {"sequence.json"};
  for (int f = 0; f < o.frames; ++f) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "left_%04d.png", f);
    names.push_back(buf);
  }
  prepare_out_dir(o.out, names, o.force);
  const fs::path dir(o.out);
  nlohmann::json frames = nlohmann::json::array();
  sim::run_sequence(std::move(scene), geo, so, o.seed, [&](const sim::SequenceFrame& f) {
    char l[64], r[64];
    std::snprintf(l, sizeof l, "left_%04d.png", f.index);
    std::snprintf(r, sizeof r, "right_%04d.png", f.index);
    write_png(dir / l, f.frame.left);
    write_png(dir / r, f.frame.right);
    nlohmann::json j = sim::truth_to_json(f.truth);
    j["frame"] = f.index;
    j["left"] = l;
    j["right"] = r;
    frames.push_back(j);
  });
  nlohmann::json seq = {{"scene", o.scene}, {"seed", o.seed}, {"frames", frames}};
  write_text(dir / "sequence.json", seq.dump(1) + "\n");
  if (o.json) {
    std::printf("%s\n", nlohmann::json({{"out", o.out}, {"frames", o.frames}}).dump(2).c_str());
  } else {
    std::printf("wrote %d stereo frames and sequence.json to %s\n", o.frames, o.out.c_str());
  }
}

}  // namespace

void add_sim_command(CLI::App& app) {
  CLI::App* sim =
      app.add_subcommand("sim", "Datasets from the simulated head and street, with truth");
  sim->require_subcommand(1);

  auto s = std::make_shared<SceneCmd>();
  CLI::App* scene = sim->add_subcommand(
      "scene",
      "One capture: left.png, right.png, scan.pcd, scan_raw.txt, truth.json, quicklook.png");
  s->head.add_to(*scene);
  std::string names;
  for (const auto& n : sim::scene_names()) names += (names.empty() ? "" : "|") + n;
  scene->add_option("--scene", s->scene, "scene: " + names)->capture_default_str();
  scene->add_option("--seed", s->seed, "scene and noise seed")->capture_default_str();
  add_street_look_options(*scene, s->worn_share, s->rough_ground, "street: ");
  scene->add_option("--out", s->out, "output folder")->required();
  scene->add_option("--tilt-from", s->tilt_from_deg, "tilt sweep start, degrees")
      ->capture_default_str();
  scene->add_option("--tilt-to", s->tilt_to_deg, "tilt sweep end, degrees")->capture_default_str();
  scene->add_option("--lines", s->lines, "scans in the tilt sweep")->capture_default_str();
  scene->add_flag("--noise-free", s->noise_free, "LRF without error sources (exact ranges, mm)");
  scene->add_flag("--force", s->force, "overwrite files in an existing folder");
  scene->add_flag("--json", s->json, "print JSON");
  scene->callback([s] { run_scene(*s); });

  auto t = std::make_shared<TemplatesCmd>();
  CLI::App* templates = sim->add_subcommand(
      "templates", "Eigenspace templates (chapter §3.1.1): 150x110, camera 400 mm high, 12 kinds");
  templates->add_option("--out", t->out, "output folder")->required();
  templates->add_flag("--chapter-432", t->chapter_432,
                      "the chapter's 432 (3 kinds per depression angle) instead of all 1728");
  auto* sunny = templates->add_flag("--sunny", t->sunny,
                                    "lit by the street's sun and sky, not an overcast sky");
  templates
      ->add_option("--sun-azimuths", t->sun_azimuths,
                   "with --sunny: one set per sun azimuth, degrees from the optical axis toward "
                   "the left (file names gain _a±NNN)")
      ->delimiter(',')
      ->needs(sunny);
  templates->add_flag("--ground", t->ground,
                      "keep the rendered floor and the cast shadow as background (not 0); "
                      "templates.json gives each bottle's object_box");
  templates->add_flag("--force", t->force, "overwrite files in an existing folder");
  templates->add_flag("--json", t->json, "print JSON");
  templates->callback([t] { run_templates(*t); });

  auto q = std::make_shared<SequenceCmd>();
  CLI::App* seq = sim->add_subcommand(
      "sequence", "The robot drives toward litter while pedestrians cross: frames + truth boxes");
  q->head.add_to(*seq);
  seq->add_option("--scene", q->scene, "scene: " + names)->capture_default_str();
  seq->add_option("--seed", q->seed, "scene and noise seed")->capture_default_str();
  seq->add_option("--frames", q->frames, "number of stereo frames")->capture_default_str();
  seq->add_option("--out", q->out, "output folder")->required();
  seq->add_flag("--force", q->force, "overwrite files in an existing folder");
  seq->add_flag("--json", q->json, "print JSON");
  seq->callback([q] { run_sequence(*q); });
}

}  // namespace osr::tools
