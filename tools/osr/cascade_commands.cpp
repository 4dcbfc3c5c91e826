#include "cascade_commands.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "osr/draw/litter_view.hpp"
#include "osr/eval/detect_cascade.hpp"
#include "osr/eval/peak_memory.hpp"
#include "osr/geometry/standard_pose.hpp"
#include "osr/io/cascade_model_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/template_folder.hpp"
#include "osr/io/voc_annotation.hpp"

namespace osr::tools {

namespace {

// Writes a trained cascade and prints what made it (render_s: street scenes only).
void write_and_print(const vision::LitterCascadeModel& model,
                     const std::map<std::string, int>& samples, std::optional<double> render_s,
                     double train_s, const std::string& out, bool json) {
  io::write_cascade_model(model, out);
  const auto bytes = std::filesystem::file_size(out);
  if (json) {
    nlohmann::json j = {{"model", out},
                        {"method", "cascade"},
                        {"trained_on", model.trained_on},
                        {"classifier", model.verifier.options().classifier},
                        {"samples", samples}};
    if (render_s) j["render_s"] = *render_s;
    j["train_s"] = train_s;
    j["model_bytes"] = bytes;
    j["peak_memory_mib"] = eval::peak_memory_mib();
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("trained %s (cascade): %s\n", out.c_str(), model.trained_on.c_str());
  for (const auto& [name, n] : samples) std::printf("  %-16s %6d samples\n", name.c_str(), n);
  if (render_s) std::printf("rendering %.1f s, ", *render_s);
  std::printf("training %.1f s, model %.1f KiB, peak memory %.0f MiB\n", train_s, bytes / 1024.0,
              eval::peak_memory_mib());
}

}  // namespace

void run_train_cascade(const CascadeTrainArgs& a) {
  io::check_output_file(a.out, a.force, "--out");
  eval::CascadeTrainingOptions o;
  o.scenes = a.scenes;
  o.first_seed = a.first_seed;
  o.cache_dir = a.cache;
  o.look = a.look;
  o.cascade.proposals.lightness_contrast = a.lightness_contrast;
  o.cascade.proposals.colour_contrast = a.colour_contrast;
  o.cascade.proposals.ground_windows = a.ground_windows;
  o.cascade.proposals.stack_overlap = a.stack_overlap;
  o.cascade.proposals.texture_gain = a.texture_gain;
  for (size_t k = 0; k < 3 && k < a.copies.size(); ++k) o.copies_per_kind[k + 1] = a.copies[k];
  o.cascade.min_confidence = a.min_confidence;
  o.cascade.nms_cover = a.nms_cover;
  o.verifier.trees = a.trees;
  o.verifier.max_depth = a.max_depth;
  o.verifier.chroma_hog = a.chroma_hog;
  o.verifier.crop_size = a.crop_size;
  o.cascade.proposals.work_width = a.work_width;
  o.refine = a.refine;
  o.cascade.refine_from = a.refine_from;
  o.refiner.ridge = a.ridge;
  o.refined_samples_per_scene = a.refined_samples;
  o.verifier.classifier = a.classifier;
  o.verifier.svm_c = a.svm_c;
  o.verifier.svm_gamma = a.svm_gamma;
  o.verifier.svm_max_background = a.svm_max_background;
  o.verifier.cnn_gate = a.cnn_gate;
  o.verifier.cnn_weight = a.cnn_weight;
  o.verifier.cnn_epochs = a.cnn_epochs;
  o.verifier.cnn_width = a.cnn_width;
  const eval::CascadeTrainingReport r = eval::train_cascade_on_scenes(o);
  write_and_print(r.model, r.samples, r.render_s, r.train_s, a.out, a.json);
}

void run_train_photo_cascade(const PhotoTrainArgs& a) {
  io::check_output_file(a.out, a.force, "--out");
  eval::PhotoCascadeOptions o;
  vision::ProposalOptions& p = o.cascade.proposals;
  if (a.lightness_contrast) p.lightness_contrast = *a.lightness_contrast;
  if (a.colour_contrast) p.colour_contrast = *a.colour_contrast;
  if (a.stack_overlap) p.stack_overlap = *a.stack_overlap;
  if (a.ground_windows) p.ground_windows = *a.ground_windows;
  if (a.min_confidence) o.cascade.min_confidence = *a.min_confidence;
  if (a.nms_cover) o.cascade.nms_cover = *a.nms_cover;
  if (a.trees) o.verifier.trees = *a.trees;
  if (a.max_depth) o.verifier.max_depth = *a.max_depth;
  if (a.chroma_hog) o.verifier.chroma_hog = *a.chroma_hog;
  if (a.variants) o.variants = *a.variants;
  if (a.negatives) o.negatives_per_photo = *a.negatives;
  if (a.crop_size) o.verifier.crop_size = *a.crop_size;
  if (a.mined) o.mined_per_photo = *a.mined;
  if (a.box_copies) o.box_copies = *a.box_copies;
  if (a.mix_scenes) o.sim_scenes = *a.mix_scenes;
  o.sim_look = a.mix_look;
  o.sim_cache_dir = a.cache;
  if (a.context) o.verifier.context = *a.context;
  if (a.max_detections) o.cascade.max_detections = *a.max_detections;
  if (a.relative_confidence) o.cascade.relative_confidence = *a.relative_confidence;
  if (a.refine) o.refine = *a.refine;
  if (a.classifier) o.verifier.classifier = *a.classifier;
  if (a.svm_c) o.verifier.svm_c = *a.svm_c;
  if (a.svm_gamma) o.verifier.svm_gamma = *a.svm_gamma;
  if (a.svm_max_background) o.verifier.svm_max_background = *a.svm_max_background;
  if (a.cnn_gate) o.verifier.cnn_gate = *a.cnn_gate;
  if (a.cnn_weight) o.verifier.cnn_weight = *a.cnn_weight;
  if (a.cnn_epochs) o.verifier.cnn_epochs = *a.cnn_epochs;
  if (a.cnn_width) o.verifier.cnn_width = *a.cnn_width;
  const auto all = io::read_voc_folder(a.voc_dir);
  const auto photos = a.half < 0 ? all : io::voc_half(all, a.half);
  eval::PhotoCascadeTraining r = eval::train_cascade_on_photos(photos, o);
  r.model.trained_on = a.voc_dir +
                       (a.half < 0 ? ""
                        : a.half   ? " (odd half)"
                                   : " (even half)") +
                       ": " + r.model.trained_on;
  write_and_print(r.model, r.samples, std::nullopt, r.train_s, a.out, a.json);
}

eval::PhotoDetectionReport photo_cascade_report(const PhotoEvalArgs& a) {
  eval::PhotoEvalOptions o;
  if (!a.model.empty()) {
    o.given_half = a.half;
    vision::LitterCascadeModel m = io::read_cascade_model(a.model);
    if (a.max_detections) m.options.max_detections = *a.max_detections;
    if (a.relative_confidence) m.options.relative_confidence = *a.relative_confidence;
    return eval::evaluate_on_photos(a.voc_dir, m, a.model, o);
  }
  o.train_half = a.train_half;
  o.eigenspace_too = a.eigenspace_too;
  std::optional<vision::LitterCascadeModel> sim;
  std::string sim_name = a.sim_model;
  if (!a.sim_model.empty()) {
    sim = io::read_cascade_model(a.sim_model);
  } else if (a.sim_scenes > 0) {
    eval::CascadeTrainingOptions t;
    t.scenes = a.sim_scenes;
    t.cache_dir = a.cache;
    sim = eval::train_cascade_on_scenes(t).model;
    sim_name = "trained here";
  }
  return eval::evaluate_cascade_protocol(a.voc_dir, sim ? &*sim : nullptr, sim_name, o);
}

void run_detect_cascade(const CascadeDetectArgs& a) {
  if (!a.out.empty()) io::check_output_file(a.out, a.force, "--out");
  const vision::LitterCascadeModel model = io::read_cascade_model(a.model);
  const cv::Mat bgr = io::read_colour_image(a.image);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<vision::FusedDetection> dets;
  if (a.scan.empty()) {
    for (const auto& d : vision::detect_litter(bgr, model))
      dets.push_back({d, std::nullopt, false});
  } else {
    // The scan as `osr sim scene` writes it: Σr, taken at the standard head angles.
    const geometry::HeadGeometry geo = io::default_head_geometry();
    const PointGrid grid = io::read_pcd(a.scan);
    dets = vision::detect_litter_fused(bgr, model.verifier, model.options,
                                       eval::measured_bodies(grid, geo), grid, geo,
                                       geometry::kStandardHeadAngles, {}, &model.refiner);
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!a.out.empty()) {
    cv::Mat view = bgr.clone();
    for (const auto& f : dets) {
      const vision::LitterDetection& d = f.detection;
      cv::rectangle(view, d.box, cv::Scalar(0, 255, 0), 2);
      cv::putText(
          view,
          std::string(vision::to_string(d.kind)) + " " + std::to_string(d.confidence).substr(0, 4),
          d.box.tl() + cv::Point2d(0, -3), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 255, 0));
    }
    io::write_image(view, a.out);
  }
  if (a.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& f : dets) {
      const vision::LitterDetection& d = f.detection;
      nlohmann::json item = {{"box", {d.box.x, d.box.y, d.box.width, d.box.height}},
                             {"class", vision::to_string(d.kind)},
                             {"confidence", d.confidence}};
      if (!a.scan.empty()) {
        item["inside_lrf_reach"] = f.inside_reach;
        item["centre_robot"] =
            f.centre_robot
                ? nlohmann::json{f.centre_robot->x(), f.centre_robot->y(), f.centre_robot->z()}
                : nlohmann::json(nullptr);
      }
      list.push_back(item);
    }
    nlohmann::json j = {{"method", "cascade"},
                        {"detections", list},
                        {"ms", ms},
                        {"image", {bgr.cols, bgr.rows}},
                        {"peak_memory_mib", eval::peak_memory_mib()}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("%s: %zu detection(s) (cascade), %.1f ms\n", a.image.c_str(), dets.size(), ms);
  for (size_t i = 0; i < dets.size(); ++i) {
    const auto& d = dets[i].detection;
    std::printf("  [%zu] %-16s box (%.0f, %.0f, %.0f×%.0f)  confidence %.2f", i,
                vision::to_string(d.kind), d.box.x, d.box.y, d.box.width, d.box.height,
                d.confidence);
    if (const auto& c = dets[i].centre_robot)
      std::printf("  centre Σr (%.3f, %.3f, %.3f) m", c->x(), c->y(), c->z());
    std::printf("\n");
  }
  if (!a.out.empty()) std::printf("annotated: %s\n", a.out.c_str());
}

namespace {

void print_slice(const char* name, const eval::CascadeSlice& c) {
  std::printf(
      "  %-16s P %.3f  R %.3f  (tp %d fp %d fn %d ignored %d; %d to find, proposals "
      "cover %.3f)\n",
      name, c.counts.precision(), c.counts.recall(), c.counts.true_positives,
      c.counts.false_positives, c.counts.false_negatives, c.counts.ignored, c.to_find,
      c.proposal_recall);
  std::string fate;
  for (const auto& [what, n] : c.fate) fate += " " + what + " " + std::to_string(n);
  if (!fate.empty()) std::printf("  %-16s  fate:%s\n", "", fate.c_str());
}

}  // namespace

namespace {

// Writes DIR/scene_<seed>.png per scene: truth, proposals and detections.
std::function<void(const eval::LabelledScene&, const std::vector<vision::ScoredBox>&,
                   const std::vector<vision::LitterDetection>&)>
scene_drawer(const std::string& dir, bool force) {
  std::filesystem::create_directories(dir);
  return [dir, force](const eval::LabelledScene& s, const std::vector<vision::ScoredBox>& scored,
                      const std::vector<vision::LitterDetection>& found) {
    std::vector<draw::TruthBox> truth;
    for (const eval::LitterTruth& t : s.litter) {
      char label[64];
      std::snprintf(label, sizeof label, "%s %.1fm", vision::to_string(t.kind), t.distance_m);
      truth.push_back(
          {t.box, label,
           t.inside && t.visible_pixels >= 100 && t.distance_m >= 0.5 && t.distance_m <= 2.0});
    }
    const std::string path = dir + "/scene_" + std::to_string(s.seed) + ".png";
    io::check_output_file(path, force, "--draw");
    io::write_image(draw::draw_litter_scene(s.bgr, truth, scored, found), path);
  };
}

}  // namespace

void run_eval_cascade(const CascadeEvalArgs& a) {
  vision::LitterCascadeModel model;
  std::string name = a.model;
  if (!a.model.empty()) {
    model = io::read_cascade_model(a.model);
  } else {
    eval::CascadeTrainingOptions t;
    t.scenes = a.train_scenes;
    t.cache_dir = a.cache;
    model = eval::train_cascade_on_scenes(t).model;
    name = "trained here: " + model.trained_on;
  }
  if (a.refine_from) model.options.refine_from = *a.refine_from;
  if (a.texture_gain) model.options.proposals.texture_gain = *a.texture_gain;
  if (a.cnn_gate || a.cnn_weight) {
    const vision::VerifierOptions& v = model.verifier.options();
    if (v.classifier != "rtrees_cnn")
      throw CLI::ValidationError("--cnn-gate/--cnn-weight", "the model's verifier has no CNN");
    model.verifier.set_cnn_blend(a.cnn_gate.value_or(v.cnn_gate),
                                 a.cnn_weight.value_or(v.cnn_weight));
  }
  eval::CascadeEvalOptions o;
  o.scenes = a.scenes;
  o.first_seed = a.first_seed;
  o.cache_dir = a.cache;
  o.look = a.look;
  o.fuse = a.fuse;
  o.fusion = a.fusion;
  if (!a.draw.empty()) o.on_scene = scene_drawer(a.draw, a.force);
  const eval::CascadeSceneReport r = eval::evaluate_cascade_on_scenes(model, name, o);
  if (a.json) {
    std::printf("%s\n", eval::to_json(r).dump(2).c_str());
    return;
  }
  std::printf("osr eval detect (cascade): %d simulated street scenes from seed %llu, model %s\n",
              r.scenes, static_cast<unsigned long long>(r.first_seed), r.model.c_str());
  std::printf("  to find: %s\n  IoU >= 0.5, %.0f ms per frame, %.0f proposals per frame\n",
              r.to_find.c_str(), r.mean_ms_per_frame, r.mean_proposals);
  print_slice("0.5-2 m, all", r.headline);
  for (const auto* group : {&r.by_class, &r.by_light, &r.by_distance})
    for (const auto& [n, c] : *group) print_slice(n.c_str(), c);
  if (r.fused_in_reach) {
    std::printf("  inside the LRF's reach (0.5-2 m):\n");
    auto with_classes = [](const char* name, const eval::CascadeSlice& total,
                           const std::map<std::string, eval::CascadeSlice>& by_class) {
      print_slice(name, total);
      for (const auto& [n, c] : by_class) print_slice(("- " + n).c_str(), c);
    };
    with_classes("camera only", *r.camera_in_reach, r.camera_in_reach_by_class);
    with_classes("fused", *r.fused_in_reach, r.fused_in_reach_by_class);
    if (r.centre_error_mm_median)
      std::printf(
          "  fused 3-D centres: %zu matched, median error %.1f mm, p90 %.1f mm, %d within "
          "30 mm\n",
          r.centre_errors_mm.size(), *r.centre_error_mm_median, *r.centre_error_mm_p90,
          r.centres_within_30_mm);
  }
  std::printf("  headline at other confidence thresholds:\n");
  for (const auto& [th, c] : r.sweep)
    std::printf("    %.1f: P %.3f R %.3f%s\n", th, c.precision(), c.recall(),
                th == r.min_confidence ? "  <- the model's" : "");
  std::printf("\nprecision %.3f recall %.3f (cascade, 0.5-2 m, all classes)\n",
              r.headline.counts.precision(), r.headline.counts.recall());
}

}  // namespace osr::tools
