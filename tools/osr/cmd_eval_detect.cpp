// osr eval detect: precision and recall (IoU ≥ 0.5) of the eigenspace detector on real
// annotated photos (Pascal-VOC), for a model trained on the simulator's templates and for one
// trained on real crops of the other half of the photos.

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>

#include "commands.hpp"
#include "eval_detect_scenes.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/voc_annotation.hpp"
#include "osr/sim/templates.hpp"
#include "osr/vision/detection_metrics.hpp"
#include "osr/vision/subspace_detector.hpp"
#include "template_sources.hpp"

namespace osr::tools {
namespace {

struct EvalOptions {
  std::string voc_dir;
  std::string model;
  int scenes = 0;
  std::uint64_t first_seed = 1;
  std::vector<int> size = {90, 66};  // template size of the model trained for --scenes
  double threshold = 0.7;
  double min_ncc = 0.0;
  bool sunny_templates = false;
  std::vector<double> sun_azimuths;  // with sunny_templates
  bool ground_templates = false;
  double upscale = 2.0;
  int k = 20;
  bool json = false;
};

const std::vector<double> kSweep = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};

struct ModelResult {
  std::string name;
  std::string trained_on;
  int templates = 0;
  std::map<double, vision::MatchCounts> at;  // threshold → counts
  double mean_ms = 0;
};

ModelResult evaluate(const std::string& name, const std::string& trained_on,
                     const vision::EigenModel& model, const std::vector<io::VocAnnotation>& test,
                     const EvalOptions& o) {
  ModelResult res;
  res.name = name;
  res.trained_on = trained_on;
  res.templates = model.templates;
  vision::DetectorOptions d;
  d.threshold = std::min(kSweep.front(), o.threshold);
  d.transposed_too = true;  // real bottles lie along either axis of the photo
  d.min_ncc = o.min_ncc;
  d.max_detections = 200;
  std::map<std::pair<int, int>, std::unique_ptr<vision::SubspaceDetector>> detectors;
  double total_ms = 0;
  for (const auto& a : test) {
    const cv::Mat photo = io::read_gray_image(a.image_path);
    cv::Mat gray;
    cv::resize(photo, gray, cv::Size(), o.upscale, o.upscale,
               o.upscale > 1 ? cv::INTER_LINEAR : cv::INTER_AREA);
    auto& det = detectors[{gray.cols, gray.rows}];
    if (!det) det = std::make_unique<vision::SubspaceDetector>(model, gray.size(), d);
    const auto t0 = std::chrono::steady_clock::now();
    const auto found = det->detect(gray);
    total_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double sx = static_cast<double>(gray.cols) / a.width;
    const double sy = static_cast<double>(gray.rows) / a.height;
    std::vector<cv::Rect2d> truth;
    for (const auto& obj : a.objects)
      truth.emplace_back(obj.box.x * sx, obj.box.y * sy, obj.box.width * sx, obj.box.height * sy);
    std::set<double> thresholds(kSweep.begin(), kSweep.end());
    thresholds.insert(o.threshold);
    for (double th : thresholds) {
      std::vector<vision::Detection> kept;
      for (const auto& f : found)
        if (f.score >= th) kept.push_back(f);
      res.at[th] += vision::match_detections(kept, truth, 0.5);
    }
  }
  res.mean_ms = test.empty() ? 0 : total_ms / test.size();
  return res;
}

nlohmann::json counts_json(const vision::MatchCounts& c) {
  return {{"precision", c.precision()},
          {"recall", c.recall()},
          {"true_positives", c.true_positives},
          {"false_positives", c.false_positives},
          {"false_negatives", c.false_negatives}};
}

SimulatorTemplates simulator_set(const EvalOptions& o) {
  return {o.sunny_templates, o.sun_azimuths, o.ground_templates};
}

void run(const EvalOptions& o) {
  if (o.scenes > 0) {
    SceneEvalOptions so;
    so.scenes = o.scenes;
    so.first_seed = o.first_seed;
    so.threshold = o.threshold;
    so.min_ncc = o.min_ncc;
    const bool given = !o.model.empty();
    const SimulatorTemplates set = simulator_set(o);
    const vision::EigenModel model = given
                                         ? io::read_eigen_model(o.model)
                                         : simulator_template_model(o.size[0], o.size[1], o.k, set);
    const nlohmann::json r = evaluate_on_scenes(
        model, given ? o.model : "simulator_templates (" + describe(set) + ")", so);
    if (o.json)
      std::printf("%s\n", r.dump(2).c_str());
    else
      print_scene_evaluation(r);
    return;
  }
  if (o.voc_dir.empty()) throw CLI::RequiredError("--voc (or --scenes)");
  const auto all = io::read_voc_folder(o.voc_dir);
  const auto train = voc_half(all, 0);
  const auto test = voc_half(all, 1);
  size_t test_boxes = 0;
  for (const auto& a : test) test_boxes += a.objects.size();
  std::vector<ModelResult> results;
  vision::TrainingOptions t;
  t.k = o.k;
  if (!o.model.empty()) {
    results.push_back(evaluate("given_model", o.model, io::read_eigen_model(o.model), test, o));
  } else {
    // The simulator's templates as the chapter shot them: the 432 subset (osr sim templates
    // --chapter-432), converted to luminance, at the chapter's 150×110.
    const SimulatorTemplates set = simulator_set(o);
    results.push_back(evaluate("simulator_templates",
                               describe(set) + " (12 kinds, 3 per depression angle, 36 rotations)",
                               simulator_template_model(t.width, t.height, t.k, set), test, o));
    auto real = vision::train_eigen_model(templates_from_voc(train), t);
    if (!real.model) throw io::InputError(o.voc_dir, "", real.error);
    results.push_back(evaluate("real_crops",
                               "crops of the even-numbered photos (" +
                                   std::to_string(train.size()) + "), aligned and augmented",
                               *real.model, test, o));
  }
  const ModelResult& main = results.back();
  const vision::MatchCounts& headline = main.at.at(o.threshold);
  if (o.json) {
    nlohmann::json models = nlohmann::json::object();
    for (const auto& r : results) {
      nlohmann::json sweep = nlohmann::json::array();
      for (const auto& [th, c] : r.at) {
        nlohmann::json row = counts_json(c);
        row["threshold"] = th;
        sweep.push_back(row);
      }
      nlohmann::json m = counts_json(r.at.at(o.threshold));
      m["trained_on"] = r.trained_on;
      m["templates"] = r.templates;
      m["mean_ms_per_photo"] = r.mean_ms;
      m["sweep"] = sweep;
      models[r.name] = m;
    }
    const nlohmann::json j = {{"precision", headline.precision()},
                              {"recall", headline.recall()},
                              {"model", main.name},
                              {"threshold", o.threshold},
                              {"iou", 0.5},
                              {"test_photos", test.size()},
                              {"test_boxes", test_boxes},
                              {"upscale", o.upscale},
                              {"data", o.voc_dir},
                              {"models", models}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf(
      "osr eval detect on %s: %zu test photos (odd-numbered), %zu boxes, IoU ≥ 0.5, "
      "photos ×%.1f, both axes searched\n",
      o.voc_dir.c_str(), test.size(), test_boxes, o.upscale);
  for (const auto& r : results) {
    std::printf("\n%s (%d templates: %s), %.0f ms per photo\n", r.name.c_str(), r.templates,
                r.trained_on.c_str(), r.mean_ms);
    std::printf("  %6s %9s %7s %5s %5s %5s\n", "R_th", "precision", "recall", "tp", "fp", "fn");
    for (const auto& [th, c] : r.at)
      std::printf("  %6.2f %9.3f %7.3f %5d %5d %5d%s\n", th, c.precision(), c.recall(),
                  c.true_positives, c.false_positives, c.false_negatives,
                  th == o.threshold ? "  ← R_th" : "");
  }
  std::printf("\nprecision %.3f recall %.3f (%s, R_th %.2f)\n", headline.precision(),
              headline.recall(), main.name.c_str(), o.threshold);
}

}  // namespace

void add_eval_detect_command(CLI::App& eval) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = eval.add_subcommand(
      "detect", "Precision/recall of bottle detection on annotated photos (Pascal-VOC)");
  cmd->add_option("--voc", o->voc_dir, "folder of photos with Pascal-VOC .xml boxes");
  cmd->add_option("--model", o->model,
                  "model to test (default: one trained on the simulator's templates and one on "
                  "the other half's crops)");
  auto* voc = cmd->get_option("--voc");
  cmd->add_option("--scenes", o->scenes,
                  "evaluate on this many simulated street scenes with truth instead (by lighting)")
      ->check(CLI::Range(1, 100000))
      ->excludes(voc);
  cmd->add_option("--first-seed", o->first_seed, "seed of the first simulated scene")
      ->capture_default_str();
  cmd->add_option(
         "--size", o->size,
         "template size W,H of the model trained for --scenes (the simulator's "
         "templates show bottles larger than the head camera does; 90×66 chosen on seeds 1–10)")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(8, 1024))
      ->capture_default_str();
  cmd->add_option("--threshold", o->threshold, "R_th")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--min-ncc", o->min_ncc,
                  "second test: approximate NCC with the best template ≥ this (0: off)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  auto* sunny = cmd->add_flag(
      "--sunny-templates", o->sunny_templates,
      "train on the 432 templates lit overcast and the same 432 in sunlight (L = 864)");
  cmd->add_option("--sun-azimuths", o->sun_azimuths,
                  "with --sunny-templates: the sunlit 432 once per sun azimuth, degrees from the "
                  "optical axis toward the left (L = 432 × (1 + n))")
      ->delimiter(',')
      ->needs(sunny);
  cmd->add_flag("--ground-templates", o->ground_templates,
                "templates with the rendered floor and the bottle's cast shadow as background "
                "instead of intensity 0");
  cmd->add_option("--upscale", o->upscale, "resize photos by this before searching")
      ->check(CLI::Range(0.25, 4.0))
      ->capture_default_str();
  cmd->add_option("--k", o->k, "K of the models trained here")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
