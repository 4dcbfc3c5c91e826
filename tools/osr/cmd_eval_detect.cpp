// osr eval detect: precision and recall (IoU ≥ 0.5) of litter detection on simulated street
// scenes or real annotated photos (Pascal-VOC): the cascade (the default) or the eigenspace
// detector, for a given model or for models trained here on the other half of the photos.

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cascade_commands.hpp"
#include "commands.hpp"
#include "osr/eval/detect_photos.hpp"
#include "osr/eval/detect_scenes.hpp"
#include "osr/eval/sim_real_montage.hpp"
#include "osr/eval/simulator_templates.hpp"
#include "osr/io/cascade_model_file.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/io/voc_annotation.hpp"
#include "street_look_options.hpp"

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
  std::string method;      // "" : the model file's, else cascade for --scenes, eigenspace for --voc
  int train_scenes = 200;  // cascade without --model: trained on seeds 1 … this
  std::string cache;
  eval::StreetLook look;
  bool fuse = false;
  vision::FusionOptions fusion;
  std::string draw;
  std::string half = "all";         // --voc with a cascade --model: the photos scored
  std::string train_half = "even";  // --voc without --model: the half the cascade trains on
  std::string sim_model;
  int sim_scenes = 40;
  bool no_eigenspace = false;
  std::string montage;
  bool force = false;
  int max_detections = 0;           // --voc --model cascade: override (0: the model's)
  double relative_confidence = -1;  // likewise (< 0: the model's)
  double refine_from = -1;          // --scenes with a cascade --model: override (< 0: the model's)
  double texture_gain = -1;         // likewise
  double cnn_gate = -1, cnn_weight = -1;  // likewise, of an rtrees_cnn verifier
};

eval::SimulatorTemplates simulator_set(const EvalOptions& o) {
  return {o.sunny_templates, o.sun_azimuths, o.ground_templates};
}

void print_scenes(const eval::SceneDetectionReport& r) {
  std::printf(
      "osr eval detect: %d simulated street scenes from seed %llu, model %s (%d×%d, K %d)\n",
      r.scenes, static_cast<unsigned long long>(r.first_seed), r.model.c_str(), r.template_width,
      r.template_height, r.k);
  std::printf("  to find: %s\n", r.to_find.c_str());
  std::printf("  IoU ≥ 0.5, %.0f ms per frame\n", r.mean_ms_per_frame);
  for (const eval::LightingResult& e : r.by_lighting) {
    std::printf("\n%s: %d scenes\n", e.lighting.c_str(), e.scenes);
    std::printf("  %6s %9s %7s %5s %5s %5s %7s\n", "R_th", "precision", "recall", "tp", "fp", "fn",
                "ignored");
    for (const eval::ThresholdCounts& t : e.sweep)
      std::printf("  %6.2f %9.3f %7.3f %5d %5d %5d %7d%s\n", t.threshold, t.counts.precision(),
                  t.counts.recall(), t.counts.true_positives, t.counts.false_positives,
                  t.counts.false_negatives, t.counts.ignored,
                  t.threshold == r.threshold ? "  ← R_th" : "");
  }
  std::printf("\nprecision %.3f recall %.3f (R_th %.2f, all scenes)\n", r.all.precision(),
              r.all.recall(), r.threshold);
}

void print_photos(const eval::PhotoDetectionReport& r) {
  const bool cascade_main = r.models.back().threshold.has_value();
  const char* which = r.protocol == "all_photos"  ? "all: the model is given"
                      : r.protocol == "odd_half"  ? "odd-numbered; even ones train"
                      : r.protocol == "even_half" ? "even-numbered; odd ones train"
                                                  : r.protocol.c_str();
  if (cascade_main)
    std::printf("osr eval detect on %s: %zu of %zu photos scored (%s), %zu boxes, IoU ≥ 0.5\n",
                r.data.c_str(), r.test_photos, r.photos_in_folder, which, r.test_boxes);
  else
    std::printf(
        "osr eval detect on %s: %zu of %zu photos scored (%s), %zu boxes, IoU ≥ 0.5, "
        "photos ×%.1f, both axes searched\n",
        r.data.c_str(), r.test_photos, r.photos_in_folder, which, r.test_boxes, r.upscale);
  for (const auto& m : r.models) {
    const bool cascade = m.threshold.has_value();
    const double model_th = m.threshold.value_or(r.threshold);
    if (cascade)
      std::printf(
          "\n%s (cascade: %s), %.0f ms per photo, %.0f proposals per photo covering %.3f of the "
          "boxes%s\n",
          m.name.c_str(), m.trained_on.c_str(), m.mean_ms, *m.mean_proposals, *m.proposal_recall,
          m.train_s > 0 ? (", trained in " + std::to_string(m.train_s).substr(0, 5) + " s").c_str()
                        : "");
    else
      std::printf("\n%s (%d templates: %s), %.0f ms per photo\n", m.name.c_str(), m.templates,
                  m.trained_on.c_str(), m.mean_ms);
    const char* th_name = cascade ? "conf" : "R_th";
    std::printf("  %6s %9s %7s %5s %5s %5s\n", th_name, "precision", "recall", "tp", "fp", "fn");
    for (const auto& [th, c] : m.at)
      std::printf("  %6.2f %9.3f %7.3f %5d %5d %5d%s\n", th, c.precision(), c.recall(),
                  c.true_positives, c.false_positives, c.false_negatives,
                  th == model_th ? (cascade ? "  ← the model's" : "  ← R_th") : "");
  }
  const eval::ModelResult& main = r.models.back();
  const double main_th = main.threshold.value_or(r.threshold);
  const vision::MatchCounts& headline = main.at.at(main_th);
  std::printf("\nprecision %.3f recall %.3f (%s, %s %.2f)\n", headline.precision(),
              headline.recall(), main.name.c_str(), main.threshold ? "confidence" : "R_th",
              main_th);
}

void run(const EvalOptions& o) {
  if (!o.montage.empty()) {
    if (o.voc_dir.empty()) throw CLI::RequiredError("--voc (the montage's real crops)");
    io::check_output_file(o.montage, o.force, "--montage");
    eval::MontageOptions mo;
    mo.cache_dir = o.cache;
    mo.look = o.look;
    io::write_image(eval::sim_vs_real_montage(io::read_voc_folder(o.voc_dir), mo), o.montage);
    std::printf("montage: %s\n", o.montage.c_str());
    return;
  }
  // The method: as asked; else the model file's; else the default, the cascade.
  const bool cascade = o.method.empty()
                           ? (!o.model.empty() ? io::model_file_method(o.model) == "cascade" : true)
                           : o.method == "cascade";
  if (cascade && o.scenes <= 0 && !o.voc_dir.empty()) {
    PhotoEvalArgs a;
    a.voc_dir = o.voc_dir;
    a.model = o.model;
    a.half = o.half == "all" ? -1 : o.half == "odd" ? 1 : 0;
    a.train_half = o.train_half == "odd" ? 1 : 0;
    a.sim_model = o.sim_model;
    a.sim_scenes = o.sim_scenes;
    a.cache = o.cache;
    a.eigenspace_too = !o.no_eigenspace;
    if (o.max_detections > 0) a.max_detections = o.max_detections;
    if (o.relative_confidence >= 0) a.relative_confidence = o.relative_confidence;
    const eval::PhotoDetectionReport r = photo_cascade_report(a);
    if (o.json)
      std::printf("%s\n", eval::to_json(r).dump(2).c_str());
    else
      print_photos(r);
    return;
  }
  if (cascade) {
    if (o.scenes <= 0) throw CLI::RequiredError("--scenes or --voc");
    run_eval_cascade({o.model, o.scenes, o.first_seed, o.train_scenes, o.cache, o.look, o.json,
                      o.fuse, o.draw, o.force, o.fusion,
                      o.refine_from >= 0 ? std::optional<double>(o.refine_from) : std::nullopt,
                      o.texture_gain >= 0 ? std::optional<double>(o.texture_gain) : std::nullopt,
                      o.cnn_gate >= 0 ? std::optional<double>(o.cnn_gate) : std::nullopt,
                      o.cnn_weight >= 0 ? std::optional<double>(o.cnn_weight) : std::nullopt});
    return;
  }
  const bool given = !o.model.empty();
  std::optional<vision::EigenModel> model;
  if (given) model = io::read_eigen_model(o.model);
  if (o.scenes > 0) {
    eval::SceneEvalOptions so;
    so.scenes = o.scenes;
    so.first_seed = o.first_seed;
    so.threshold = o.threshold;
    so.min_ncc = o.min_ncc;
    const eval::SimulatorTemplates set = simulator_set(o);
    if (!model) model = eval::simulator_template_model(o.size[0], o.size[1], o.k, set);
    const eval::SceneDetectionReport r = eval::evaluate_on_scenes(
        *model, given ? o.model : "simulator_templates (" + eval::describe(set) + ")", so);
    if (o.json)
      std::printf("%s\n", eval::to_json(r).dump(2).c_str());
    else
      print_scenes(r);
    return;
  }
  if (o.voc_dir.empty()) throw CLI::RequiredError("--voc (or --scenes)");
  eval::PhotoEvalOptions po;
  po.threshold = o.threshold;
  po.min_ncc = o.min_ncc;
  po.upscale = o.upscale;
  po.k = o.k;
  po.templates = simulator_set(o);
  const eval::PhotoDetectionReport r = eval::evaluate_on_photos(o.voc_dir, model, o.model, po);
  if (o.json)
    std::printf("%s\n", eval::to_json(r).dump(2).c_str());
  else
    print_photos(r);
}

}  // namespace

void add_eval_detect_command(CLI::App& eval) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = eval.add_subcommand(
      "detect", "Precision/recall of litter detection on simulated scenes or annotated photos");
  cmd->add_option("--voc", o->voc_dir, "folder of photos with Pascal-VOC .xml boxes");
  cmd->add_option("--model", o->model,
                  "model to test, on every photo of --voc (default: one trained on the "
                  "simulator's templates and one on the even photos' crops, scored on the odd)");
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
  cmd->add_option("--method", o->method,
                  "eigenspace (the chapter's R test) or cascade (proposals + trained verifier); "
                  "default: --model's, else cascade")
      ->check(CLI::IsMember({"eigenspace", "cascade"}));
  cmd->add_option("--train-scenes", o->train_scenes,
                  "cascade without --model: train on seeds 1 … this first")
      ->check(CLI::Range(1, 999))
      ->capture_default_str();
  cmd->add_option("--cache", o->cache, "cascade: folder to keep rendered scenes in");
  add_street_look_options(
      *cmd, o->look.worn_share, o->look.rough_ground,
      "cascade --scenes: of the scenes scored; --montage: a row of them worn; ");
  cmd->add_flag("--fuse", o->fuse,
                "cascade: also run a tilt scan per scene and score the fused detections inside "
                "the LRF's reach");
  auto* fuse = cmd->get_option("--fuse");
  cmd->add_option("--fusion-min-confidence", o->fusion.lrf_min_confidence,
                  "--fuse: the vote share at which an LRF body's box is kept as litter")
      ->check(CLI::Range(0.0, 1.0))
      ->needs(fuse)
      ->capture_default_str();
  cmd->add_option("--fusion-match-iou", o->fusion.match_iou,
                  "--fuse: IoU of a detection and a body's box that makes them one object")
      ->check(CLI::Range(0.01, 1.0))
      ->needs(fuse)
      ->capture_default_str();
  cmd->add_option("--fusion-keep-unconfirmed", o->fusion.keep_unconfirmed,
                  "--fuse: a detection inside the LRF's reach that no body confirms is kept "
                  "only at this vote share")
      ->check(CLI::Range(0.0, 1.0))
      ->needs(fuse)
      ->capture_default_str();
  cmd->add_option("--draw", o->draw,
                  "cascade: folder to write each scene's picture to (truth green, proposals "
                  "blue, detections yellow when right and red when false)");
  cmd->add_option("--half", o->half,
                  "--voc with a cascade --model: score all photos, or the even or odd half")
      ->check(CLI::IsMember({"all", "even", "odd"}))
      ->capture_default_str();
  cmd->add_option("--train-half", o->train_half,
                  "--voc without --model: the half the cascade trains on (the other is scored)")
      ->check(CLI::IsMember({"even", "odd"}))
      ->capture_default_str();
  cmd->add_option("--sim-model", o->sim_model,
                  "--voc without --model: the street cascade model whose verifier gives the "
                  "sim-to-real gap (default: one trained here on --sim-scenes)");
  cmd->add_option("--sim-scenes", o->sim_scenes,
                  "--voc without --model: street scenes (seeds 1 …) to train the sim-only "
                  "cascade on (0: no gap figure)")
      ->check(CLI::Range(0, 999))
      ->capture_default_str();
  cmd->add_option("--max-detections", o->max_detections,
                  "--voc with a cascade --model: at most this many detections per photo instead "
                  "of the model's")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--relative-confidence", o->relative_confidence,
                  "--voc with a cascade --model: drop detections below this share of the "
                  "photo's most confident one, instead of the model's setting")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--refine-from", o->refine_from,
                  "--scenes with a cascade --model: refine the boxes the verifier gives this "
                  "confidence or more, instead of the model's setting (1: hardly any)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--texture-gain", o->texture_gain,
                  "--scenes with a cascade --model: the proposals' texture gain instead of the "
                  "model's (0 = fixed contrast thresholds)")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--cnn-gate", o->cnn_gate,
                  "--scenes with an rtrees_cnn --model: ask the CNN from this forest confidence "
                  "instead of the model's")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--cnn-weight", o->cnn_weight,
                  "--scenes with an rtrees_cnn --model: the CNN's weight instead of the model's")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--no-eigenspace", o->no_eigenspace,
                "--voc without --model: skip the eigenspace models");
  cmd->add_option("--montage", o->montage,
                  "with --voc: write a PNG of simulated litter crops beside the photos' crops "
                  "(96×96, 8 each) instead of evaluating");
  cmd->add_flag("--force", o->force,
                "replace --montage, or the pictures in --draw, when they exist");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
