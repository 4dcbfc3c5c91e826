// osr train: an eigenspace model (ALGORITHMS.md §3.2) from a folder of templates, from
// annotated photos (Pascal-VOC), or from the built-in synthetic bottles; or a litter cascade
// (issue 11) from simulated street scenes or, the default with --from-voc, from the photos.

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cascade_commands.hpp"
#include "commands.hpp"
#include "osr/draw/eigen_montage.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/io/template_folder.hpp"
#include "osr/io/voc_annotation.hpp"
#include "osr/synthetic/synthetic_bottles.hpp"
#include "street_look_options.hpp"

namespace osr::tools {
namespace {

struct TrainOptions {
  std::vector<std::string> templates_dirs;  // one or more folders, their templates together
  std::string voc_dir;
  bool synthetic = false;
  std::string out;
  std::string montage;
  int k = 20;
  double cumulative = 0;
  std::vector<int> size = {150, 110};
  double threshold = 0.7;
  bool json = false;
  std::string method;  // "": cascade with --from-voc, eigenspace with --templates, --synthetic
  CascadeTrainArgs cascade;  // --method cascade
  std::string half = "all";  // --from-voc cascade: which photos train
  int variants = 0, negatives = 0, crop_size = 0, max_detections = 0, mined = -1, mix_scenes = -1,
      box_copies = -1;  // --from-voc (0 / -1: the default)
  double context = -1, relative_confidence = -1;
  bool force = false;
};

nlohmann::json summary_json(const vision::ScoreSummary& s) {
  return {{"min", s.min},
          {"p10", s.p10},
          {"median", s.median},
          {"mean", s.mean},
          {"p90", s.p90},
          {"max", s.max},
          {"fraction_at_or_above_threshold", s.fraction_at_or_above}};
}

void print_summary(const char* name, const vision::ScoreSummary& s, double th) {
  std::printf(
      "  %-12s min %.3f  p10 %.3f  median %.3f  mean %.3f  p90 %.3f  max %.3f  ≥ %.2f: %.1f %%\n",
      name, s.min, s.p10, s.median, s.mean, s.p90, s.max, th, 100 * s.fraction_at_or_above);
}

// The templates to train on, their object boxes and where they came from.
struct TrainingSet {
  std::vector<cv::Mat> templates;
  std::vector<cv::Rect2f> object_boxes;  // empty: found by brightness
  std::string source;
};

TrainingSet training_set(const TrainOptions& o) {
  TrainingSet set;
  std::vector<cv::Mat>& templates = set.templates;
  std::vector<cv::Rect2f>& object_boxes = set.object_boxes;
  std::string& source = set.source;
  if (!o.templates_dirs.empty()) {
    for (const std::string& dir : o.templates_dirs) {
      const io::TemplateFolder folder = io::read_template_folder(dir);
      templates.insert(templates.end(), folder.images.begin(), folder.images.end());
      object_boxes.insert(object_boxes.end(), folder.object_boxes.begin(),
                          folder.object_boxes.end());
      if (!source.empty()) source += " + ";
      source += dir;
    }
  } else if (!o.voc_dir.empty()) {
    templates = io::templates_from_voc(io::read_voc_folder(o.voc_dir));
    source = o.voc_dir + " (VOC boxes, aligned + augmented)";
    if (templates.empty())
      throw io::InputError(o.voc_dir, "", "no usable boxes in the annotations");
  } else {
    templates = synthetic::synthetic_template_set(12, 36, cv::Size(o.size[0], o.size[1]));
    source = "built-in synthetic bottles (12 kinds × 36 rotations)";
  }
  return set;
}

// What the self-score check (ALGORITHMS.md §3.2) and Eq. 15 give for the trained model.
struct SelfScores {
  vision::ScoreSummary with_u0, without_u0;
  double mu_d = 0, mu_e = 0;  // μ(K), d and d² forms
};

void print_json(const TrainOptions& o, const std::string& source, const vision::TrainingResult& r,
                const SelfScores& s) {
  const vision::EigenModel& m = *r.model;
  const auto& [with_u0, without_u0, mu_d, mu_e] = s;
  nlohmann::json j = {
      {"model", o.out},
      {"source", source},
      {"templates", m.templates},
      {"width", m.width},
      {"height", m.height},
      {"k", m.k},
      {"k_clamped_to_rank", r.k_clamped},
      {"rank", m.rank()},
      {"normalisation", "zero_mean_unit_norm"},
      {"mu_d", mu_d},
      {"mu_energy", mu_e},
      {"cumulative_d", m.cumulative_d},
      {"cumulative_energy", m.cumulative_energy},
      {"self_score",
       {{"threshold", o.threshold},
        {"with_u0", summary_json(with_u0)},
        {"without_u0", summary_json(without_u0)}}},
  };
  if (!o.montage.empty()) j["montage"] = o.montage;
  std::printf("%s\n", j.dump(2).c_str());
}

void print_text(const TrainOptions& o, const std::string& source, const vision::TrainingResult& r,
                const SelfScores& s) {
  const vision::EigenModel& m = *r.model;
  const auto& [with_u0, without_u0, mu_d, mu_e] = s;
  std::printf("trained %s: %d templates %d×%d from %s\n", o.out.c_str(), m.templates, m.width,
              m.height, source.c_str());
  std::printf("normalisation: zero mean, unit norm (templates and patches alike)\n");
  std::printf("K = %d%s (rank of the centred Q: %d); basis u_0 … u_K\n", m.k,
              r.k_clamped ? ", lowered to the rank" : "", m.rank());
  std::printf("cumulative proportion: μ(K) of Eq. 15 sums d; the energy form sums d²\n");
  std::printf("  %4s %8s %8s\n", "K", "μ (d)", "energy");
  for (int i = 0; i < m.rank(); ++i) {
    const int kk = i + 1;
    if (kk > 30 && kk != m.k && kk != m.rank() && kk % 50 != 0) continue;
    std::printf("  %4d %8.4f %8.4f%s\n", kk, m.cumulative_d[i], m.cumulative_energy[i],
                kk == m.k ? "   ← chosen" : "");
  }
  std::printf("each template's own R (ALGORITHMS.md §3.2 check) vs R_th = %.2f:\n", o.threshold);
  print_summary("with u_0", with_u0, o.threshold);
  print_summary("without u_0", without_u0, o.threshold);
  if (!o.montage.empty()) std::printf("montage: %s\n", o.montage.c_str());
}

void run(const TrainOptions& o) {
  // Every output is checked before the (long) training, and before anything is written.
  io::check_output_file(o.out, o.force, "--out");
  if (!o.montage.empty()) io::check_output_file(o.montage, o.force, "--montage");
  const TrainingSet set = training_set(o);
  const std::vector<cv::Mat>& templates = set.templates;
  const std::string& source = set.source;
  vision::TrainingOptions t;
  t.width = o.size[0];
  t.height = o.size[1];
  t.k = o.k;
  t.cumulative = o.cumulative;
  const vision::TrainingResult r = vision::train_eigen_model(templates, t, set.object_boxes);
  if (!r.model) throw io::InputError(source, "", r.error);
  const vision::EigenModel& m = *r.model;
  // The montage is drawn first: when it cannot be made, no model is written either.
  const cv::Mat montage = o.montage.empty() ? cv::Mat() : draw::eigen_montage(m, templates, 8);
  io::write_eigen_model(m, o.out);
  if (!o.montage.empty()) io::write_image(montage, o.montage);

  const auto with_u0 = vision::summarise_scores(vision::template_self_scores(m, true), o.threshold);
  const auto without_u0 =
      vision::summarise_scores(vision::template_self_scores(m, false), o.threshold);
  const double mu_d = m.k > 0 ? m.cumulative_d[m.k - 1] : 0.0;
  const double mu_e = m.k > 0 ? m.cumulative_energy[m.k - 1] : 0.0;
  const SelfScores scores{with_u0, without_u0, mu_d, mu_e};
  if (o.json)
    print_json(o, source, r, scores);
  else
    print_text(o, source, r, scores);
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* cmd = app.add_subcommand(
      "train",
      "Train a litter model: the cascade (proposals + verifier) from annotated photos or "
      "street scenes, or the eigenspace model (KL expansion, Eq. 11–16) from templates");
  auto* tdir = cmd->add_option("--templates", o->templates_dirs,
                               "folder of template images (PNG/JPEG/…), resized to --size; "
                               "repeat to train on several folders together");
  auto* vdir = cmd->add_option("--from-voc", o->voc_dir,
                               "folder of photos with Pascal-VOC .xml boxes to cut templates from");
  auto* syn = cmd->add_flag("--synthetic", o->synthetic,
                            "the built-in synthetic bottles (12 kinds × 36 rotations)");
  tdir->excludes(vdir)->excludes(syn);
  vdir->excludes(syn);
  cmd->add_option("--out", o->out, "model file to write")->required();
  auto* k = cmd->add_option("--k", o->k, "K: eigen-images beside u_0")
                ->check(CLI::Range(0, 10000))
                ->capture_default_str();
  auto* mu = cmd->add_option("--cumulative", o->cumulative,
                             "choose the smallest K with μ(K) ≥ this (Eq. 15)")
                 ->check(CLI::Range(0.0, 1.0));
  k->excludes(mu);
  cmd->add_option("--size", o->size, "template size W,H in pixels")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(2, 4096))
      ->capture_default_str();
  cmd->add_option("--threshold", o->threshold, "R_th for the self-score check")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--montage", o->montage, "PNG of eigen-images and reconstructions to write");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_option("--method", o->method,
                  "eigenspace (the chapter's KL model) or cascade (proposals + a trained "
                  "verifier: on the --from-voc photos, else on simulated street scenes); "
                  "default: cascade with --from-voc, eigenspace with --templates / --synthetic")
      ->check(CLI::IsMember({"eigenspace", "cascade"}));
  cmd->add_option("--half", o->half,
                  "--from-voc cascade: train on all photos, or the even- or odd-numbered half")
      ->check(CLI::IsMember({"all", "even", "odd"}))
      ->capture_default_str();
  cmd->add_option("--variants", o->variants,
                  "--from-voc cascade: flips and quarter turns of each photo trained on (1 … 8)")
      ->check(CLI::Range(1, 8));
  cmd->add_option("--negatives", o->negatives,
                  "--from-voc cascade: hard negatives (proposals missing every box) per photo copy")
      ->check(CLI::Range(1, 10000));
  cmd->add_option("--mix-scenes", o->mix_scenes,
                  "--from-voc cascade: simulated street scenes (seeds 1 …) mixed into the "
                  "training (0 = photos only)")
      ->check(CLI::Range(0, 999));
  cmd->add_option("--box-copies", o->box_copies,
                  "--from-voc cascade: jittered copies of each box per photo copy")
      ->check(CLI::Range(0, 100));
  cmd->add_option("--mined", o->mined,
                  "--from-voc cascade: misses the first forest scores highest, added as negatives "
                  "per photo copy before a second forest (0 = one forest)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--crop-size", o->crop_size,
                  "cascade: the verifier's HOG crop side (a multiple of 8; default 32 for "
                  "street scenes, 48 for photos)")
      ->check(CLI::Range(16, 256));
  cmd->add_option("--context", o->context,
                  "--from-voc cascade: the verifier's crop margin, share of the box")
      ->check(CLI::Range(0.0, 2.0));
  cmd->add_option("--relative-confidence", o->relative_confidence,
                  "--from-voc cascade: drop detections below this share of the photo's most "
                  "confident one")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--max-detections", o->max_detections,
                  "--from-voc cascade: at most this many detections per photo")
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--scenes", o->cascade.scenes, "cascade: training street scenes")
      ->check(CLI::Range(1, 999))
      ->capture_default_str();
  cmd->add_option("--first-seed", o->cascade.first_seed,
                  "cascade: seed of the first training scene (keep scenes below 1000)")
      ->capture_default_str();
  cmd->add_option("--cache", o->cascade.cache, "cascade: folder to keep rendered scenes in");
  add_street_look_options(*cmd, o->cascade.look.worn_share, o->cascade.look.rough_ground,
                          "cascade: ", "; --from-voc: of --mix-scenes");
  cmd->add_option("--lightness-contrast", o->cascade.lightness_contrast,
                  "cascade proposals: |ΔL*| against the ground that marks a pixel")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--colour-contrast", o->cascade.colour_contrast,
                  "cascade proposals: ‖Δ(a*, b*)‖ against the ground that marks a pixel")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--ground-windows", o->cascade.ground_windows,
                  "cascade proposals: median windows (pixels) of the ground estimates")
      ->delimiter(',')
      ->check(CLI::Range(3, 4096));
  cmd->add_option(
         "--stack-overlap", o->cascade.stack_overlap,
         "cascade proposals: overlap of two stacked (or side-by-side) boxes that also gives their "
         "union (0 = no unions)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--texture-gain", o->cascade.texture_gain,
                  "cascade proposals (street): mark a pixel only where its contrast also reaches "
                  "this × the ground's own around it (0 = fixed thresholds)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--copies", o->cascade.copies,
                  "cascade training: samples per truth box of a lying bottle, a standing bottle "
                  "and a can (the box and jittered copies)")
      ->delimiter(',')
      ->expected(3)
      ->check(CLI::Range(1, 50));
  cmd->add_option("--min-confidence", o->cascade.min_confidence,
                  "cascade: the verifier's litter vote share to keep a detection")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--nms-cover", o->cascade.nms_cover,
                  "cascade: a detection lying inside a more confident one (or it inside the "
                  "detection) by this share of the smaller box is dropped (1 = off)")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  cmd->add_option("--trees", o->cascade.trees, "cascade verifier: trees in the forest")
      ->check(CLI::Range(1, 2000))
      ->capture_default_str();
  cmd->add_option("--max-depth", o->cascade.max_depth, "cascade verifier: depth of each tree")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--chroma-hog", o->cascade.chroma_hog,
                  "cascade verifier: also HOG of the crop's chroma (true/false)")
      ->capture_default_str();
  cmd->add_option("--classifier", o->cascade.classifier,
                  "cascade verifier: rtrees (a random forest), svm (linear) or svm_rbf (OpenCV "
                  "ml), or rtrees_cnn (the forest and a small dlib CNN on the crops; "
                  "docs/vision.md \"Why RTrees\" measures them)")
      ->check(CLI::IsMember({"rtrees", "svm", "svm_rbf", "rtrees_cnn"}))
      ->capture_default_str();
  cmd->add_option("--svm-c", o->cascade.svm_c,
                  "cascade verifier, svm / svm_rbf: the margin's C (0 = the best on the tuning "
                  "seeds: 0.1 linear, 3 RBF)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--svm-gamma", o->cascade.svm_gamma,
                  "cascade verifier, svm_rbf: the kernel's gamma on standardised features "
                  "(0 = 1 / feature count)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--svm-background", o->cascade.svm_max_background,
                  "cascade verifier, svm / svm_rbf: at most this many background samples, a "
                  "random subset (0 = all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--cnn-gate", o->cascade.cnn_gate,
                  "cascade verifier, rtrees_cnn: the CNN is asked about boxes the forest gives "
                  "this confidence or more")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--cnn-weight", o->cascade.cnn_weight,
                  "cascade verifier, rtrees_cnn: the CNN's weight against the forest's")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--cnn-epochs", o->cascade.cnn_epochs,
                  "cascade verifier, rtrees_cnn: passes over the training crops")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--cnn-width", o->cascade.cnn_width,
                  "cascade verifier, rtrees_cnn: filters of the CNN's first layer (8 keeps 30 "
                  "frames/s on 2 cores; 16 is more accurate and slower)")
      ->check(CLI::IsMember({8, 16}))
      ->capture_default_str();
  cmd->add_option("--work-width", o->cascade.work_width,
                  "cascade proposals: the frame is searched at this width")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  cmd->add_option("--refine", o->cascade.refine,
                  "cascade: also learn a box refiner that moves a loose proposal onto its object "
                  "(true/false)")
      ->capture_default_str();
  cmd->add_option("--refine-from", o->cascade.refine_from,
                  "cascade: proposals the verifier gives this confidence or more are refined")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--ridge", o->cascade.ridge, "cascade box refiner: ridge λ")
      ->check(CLI::Range(1e-6, 1e6))
      ->capture_default_str();
  cmd->add_option("--refined-samples", o->cascade.refined_samples,
                  "cascade: refined boxes per scene a second forest also learns from (0 = one "
                  "forest)")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_flag("--force", o->force, "replace --out and --montage when they exist");
  cmd->callback([o, cmd] {
    const bool photos = !o->voc_dir.empty();
    if (photos && o->method != "eigenspace") {
      PhotoTrainArgs a;
      a.out = o->out;
      a.voc_dir = o->voc_dir;
      a.half = o->half == "all" ? -1 : o->half == "odd" ? 1 : 0;
      a.json = o->json;
      a.force = o->force;
      auto given = [&](const char* name) { return cmd->get_option(name)->count() > 0; };
      if (given("--lightness-contrast")) a.lightness_contrast = o->cascade.lightness_contrast;
      if (given("--colour-contrast")) a.colour_contrast = o->cascade.colour_contrast;
      if (given("--stack-overlap")) a.stack_overlap = o->cascade.stack_overlap;
      if (given("--ground-windows")) a.ground_windows = o->cascade.ground_windows;
      if (given("--min-confidence")) a.min_confidence = o->cascade.min_confidence;
      if (given("--nms-cover")) a.nms_cover = o->cascade.nms_cover;
      if (given("--trees")) a.trees = o->cascade.trees;
      if (given("--max-depth")) a.max_depth = o->cascade.max_depth;
      if (given("--chroma-hog")) a.chroma_hog = o->cascade.chroma_hog;
      if (given("--refine")) a.refine = o->cascade.refine;
      if (given("--classifier")) a.classifier = o->cascade.classifier;
      if (given("--svm-c")) a.svm_c = o->cascade.svm_c;
      if (given("--svm-gamma")) a.svm_gamma = o->cascade.svm_gamma;
      if (given("--svm-background")) a.svm_max_background = o->cascade.svm_max_background;
      if (given("--cnn-gate")) a.cnn_gate = o->cascade.cnn_gate;
      if (given("--cnn-weight")) a.cnn_weight = o->cascade.cnn_weight;
      if (given("--cnn-epochs")) a.cnn_epochs = o->cascade.cnn_epochs;
      if (given("--cnn-width")) a.cnn_width = o->cascade.cnn_width;
      if (o->variants > 0) a.variants = o->variants;
      if (o->negatives > 0) a.negatives = o->negatives;
      if (o->crop_size > 0) a.crop_size = o->crop_size;
      if (o->mined >= 0) a.mined = o->mined;
      if (o->box_copies >= 0) a.box_copies = o->box_copies;
      if (o->mix_scenes >= 0) a.mix_scenes = o->mix_scenes;
      a.cache = o->cascade.cache;
      a.mix_look = o->cascade.look;
      if (o->context >= 0) a.context = o->context;
      if (o->max_detections > 0) a.max_detections = o->max_detections;
      if (o->relative_confidence >= 0) a.relative_confidence = o->relative_confidence;
      run_train_photo_cascade(a);
      return;
    }
    if (o->method == "cascade") {
      if (!o->templates_dirs.empty() || !o->voc_dir.empty() || o->synthetic)
        throw CLI::ValidationError("--method cascade",
                                   "trains on photos (--from-voc) or simulated street scenes "
                                   "(--scenes), not templates");
      if (o->crop_size > 0) o->cascade.crop_size = o->crop_size;
      o->cascade.out = o->out;
      o->cascade.json = o->json;
      o->cascade.force = o->force;
      run_train_cascade(o->cascade);
      return;
    }
    if (o->templates_dirs.empty() && o->voc_dir.empty() && !o->synthetic)
      throw CLI::RequiredError("one of --templates, --from-voc, --synthetic");
    run(*o);
  });
}

}  // namespace osr::tools
