#include "osr/eval/detect_photos.hpp"

#include <chrono>
#include <filesystem>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <set>

#include "osr/core/error.hpp"
#include "osr/eval/detect_scenes.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/template_folder.hpp"
#include "osr/io/voc_annotation.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {
namespace {

const std::vector<double> kPhotoThresholds = {0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};

ModelResult evaluate(const std::string& name, const std::string& trained_on,
                     const vision::EigenModel& model, const std::vector<io::VocAnnotation>& test,
                     const PhotoEvalOptions& o) {
  ModelResult res;
  res.name = name;
  res.trained_on = trained_on;
  res.templates = model.templates;
  vision::DetectorOptions d;
  d.threshold = std::min(kPhotoThresholds.front(), o.threshold);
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
    std::set<double> thresholds(kPhotoThresholds.begin(), kPhotoThresholds.end());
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

}  // namespace

std::string PhotoEvalOptions::validate() const {
  if (!(threshold >= 0 && threshold <= 1)) return "threshold must lie in [0, 1]";
  if (!(min_ncc >= 0 && min_ncc <= 1)) return "min_ncc must lie in [0, 1]";
  if (!(upscale >= 0.25 && upscale <= 4)) return "upscale must lie in [0.25, 4]";
  if (k < 1) return "k must be >= 1";
  if (given_half < -1 || given_half > 1) return "given_half must be -1, 0 or 1";
  if (train_half < 0 || train_half > 1) return "train_half must be 0 or 1";
  if (std::string bad = cascade.validate(); !bad.empty()) return "cascade: " + bad;
  return {};
}

namespace {

// The simulator-template model and the model of the training photos' crops, on `test`.
std::vector<ModelResult> eigenspace_results(const std::string& voc_dir,
                                            const std::vector<io::VocAnnotation>& train,
                                            const std::vector<io::VocAnnotation>& test,
                                            const PhotoEvalOptions& o) {
  std::vector<ModelResult> results;
  vision::TrainingOptions t;
  t.k = o.k;
  // The simulator's templates as the chapter shot them: the 432 subset (osr sim templates
  // --chapter-432), converted to luminance, at the chapter's 150×110.
  const SimulatorTemplates& set = o.templates;
  results.push_back(evaluate("simulator_templates",
                             describe(set) + " (12 kinds, 3 per depression angle, 36 rotations)",
                             simulator_template_model(t.width, t.height, t.k, set), test, o));
  auto real = vision::train_eigen_model(io::templates_from_voc(train), t);
  if (!real.model) throw io::InputError(voc_dir, "", real.error);
  results.push_back(evaluate("real_crops",
                             "crops of the " + std::string(o.train_half ? "odd" : "even") +
                                 "-numbered photos (" + std::to_string(train.size()) +
                                 "), aligned and augmented",
                             *real.model, test, o));
  return results;
}

PhotoDetectionReport photo_report(const std::string& voc_dir, const std::string& protocol,
                                  std::size_t in_folder, const std::vector<io::VocAnnotation>& test,
                                  std::vector<ModelResult> results, const PhotoEvalOptions& o) {
  PhotoDetectionReport report;
  report.data = voc_dir;
  report.protocol = protocol;
  report.photos_in_folder = in_folder;
  report.test_photos = test.size();
  for (const auto& a : test) {
    report.scored_photos.push_back(std::filesystem::path(a.image_path).filename().string());
    report.test_boxes += a.objects.size();
  }
  report.threshold = o.threshold;
  report.upscale = o.upscale;
  report.models = std::move(results);
  return report;
}

ModelResult cascade_result(const std::string& name, const std::string& trained_on,
                           const vision::LitterVerifier& verifier,
                           const vision::CascadeOptions& options,
                           const std::vector<io::VocAnnotation>& test,
                           const vision::BoxRefiner* refiner = nullptr) {
  const PhotoCascadeScore s = score_cascade_on_photos(verifier, options, test, refiner);
  ModelResult m;
  m.name = name;
  m.trained_on = trained_on;
  m.at = s.at;
  m.mean_ms = s.mean_ms;
  m.threshold = options.min_confidence;
  m.proposal_recall = s.proposal_recall;
  m.mean_proposals = s.mean_proposals;
  return m;
}

const char* half_name(int half) {
  return half < 0 ? "all_photos" : half ? "odd_half" : "even_half";
}

}  // namespace

PhotoDetectionReport evaluate_on_photos(const std::string& voc_dir,
                                        const std::optional<vision::EigenModel>& given,
                                        const std::string& given_name, const PhotoEvalOptions& o) {
  require_valid(o, "evaluate_on_photos");
  const auto all = io::read_voc_folder(voc_dir);
  // A given model needs no training photos: all are scored. Otherwise the even half trains.
  const auto train = given ? std::vector<io::VocAnnotation>{} : io::voc_half(all, 0);
  const auto test = given ? all : io::voc_half(all, 1);
  std::vector<ModelResult> results;
  if (given)
    results.push_back(evaluate("given_model", given_name, *given, test, o));
  else
    results = eigenspace_results(voc_dir, train, test, o);
  return photo_report(voc_dir, given ? "all_photos" : "odd_half", all.size(), test,
                      std::move(results), o);
}

PhotoDetectionReport evaluate_on_photos(const std::string& voc_dir,
                                        const vision::LitterCascadeModel& given,
                                        const std::string& given_name, const PhotoEvalOptions& o) {
  require_valid(o, "evaluate_on_photos");
  const auto all = io::read_voc_folder(voc_dir);
  const auto test = o.given_half < 0 ? all : io::voc_half(all, o.given_half);
  std::vector<ModelResult> results;
  results.push_back(cascade_result("given_model", given_name + ": " + given.trained_on,
                                   given.verifier, given.options, test, &given.refiner));
  return photo_report(voc_dir, half_name(o.given_half), all.size(), test, std::move(results), o);
}

PhotoDetectionReport evaluate_cascade_protocol(const std::string& voc_dir,
                                               const vision::LitterCascadeModel* sim,
                                               const std::string& sim_name,
                                               const PhotoEvalOptions& o) {
  require_valid(o, "evaluate_cascade_protocol");
  const auto all = io::read_voc_folder(voc_dir);
  const auto train = io::voc_half(all, o.train_half);
  const auto test = io::voc_half(all, 1 - o.train_half);
  std::vector<ModelResult> results;
  if (o.eigenspace_too) results = eigenspace_results(voc_dir, train, test, o);
  if (sim) {
    // The street verifier as trained, behind the photo proposals: what the simulator alone
    // teaches about real bottles (the street proposals drop boxes over 60 % of the frame).
    vision::CascadeOptions options = o.cascade.cascade;
    options.min_confidence = sim->options.min_confidence;
    results.push_back(cascade_result("simulator_cascade",
                                     sim_name + ": " + sim->trained_on + "; photo proposals",
                                     sim->verifier, options, test));
  }
  const PhotoCascadeTraining trained = train_cascade_on_photos(train, o.cascade);
  ModelResult main = cascade_result("cascade", trained.model.trained_on, trained.model.verifier,
                                    trained.model.options, test, &trained.model.refiner);
  main.train_s = trained.train_s;
  results.push_back(std::move(main));
  return photo_report(voc_dir, o.train_half ? "even_half" : "odd_half", all.size(), test,
                      std::move(results), o);
}

nlohmann::json to_json(const PhotoDetectionReport& r) {
  // The photo figures have no don't-care boxes, so no "ignored".
  auto counts = [](const vision::MatchCounts& c) {
    nlohmann::json j = counts_json(c);
    j.erase("ignored");
    return j;
  };
  const ModelResult& main = r.models.back();
  const double main_th = main.threshold.value_or(r.threshold);
  const vision::MatchCounts& headline = main.at.at(main_th);
  nlohmann::json models = nlohmann::json::object();
  for (const auto& m : r.models) {
    const double model_th = m.threshold.value_or(r.threshold);
    nlohmann::json sweep = nlohmann::json::array();
    for (const auto& [th, c] : m.at) {
      nlohmann::json row = counts(c);
      row["threshold"] = th;
      sweep.push_back(row);
    }
    nlohmann::json entry = counts(m.at.at(model_th));
    entry["trained_on"] = m.trained_on;
    if (m.threshold) {
      entry["method"] = "cascade";
      entry["min_confidence"] = *m.threshold;
      entry["proposal_recall"] = *m.proposal_recall;
      entry["mean_proposals_per_photo"] = *m.mean_proposals;
      if (m.train_s > 0) entry["train_s"] = m.train_s;
    } else {
      entry["method"] = "eigenspace";
      entry["templates"] = m.templates;
    }
    entry["mean_ms_per_photo"] = m.mean_ms;
    entry["sweep"] = sweep;
    models[m.name] = entry;
  }
  return {{"precision", headline.precision()},
          {"recall", headline.recall()},
          {"model", main.name},
          {"threshold", main_th},
          {"iou", r.iou},
          {"protocol", r.protocol},
          {"photos_in_folder", r.photos_in_folder},
          {"test_photos", r.test_photos},
          {"test_boxes", r.test_boxes},
          {"scored_photos", r.scored_photos},
          {"upscale", r.upscale},
          {"data", r.data},
          {"models", models}};
}

}  // namespace osr::eval
