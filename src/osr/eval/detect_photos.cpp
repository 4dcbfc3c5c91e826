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
  return {};
}

PhotoDetectionReport evaluate_on_photos(const std::string& voc_dir,
                                        const std::optional<vision::EigenModel>& given,
                                        const std::string& given_name, const PhotoEvalOptions& o) {
  require_valid(o, "evaluate_on_photos");
  const auto all = io::read_voc_folder(voc_dir);
  // A given model needs no training photos: all are scored. Otherwise the even half trains.
  const auto train = given ? std::vector<io::VocAnnotation>{} : io::voc_half(all, 0);
  const auto test = given ? all : io::voc_half(all, 1);
  std::size_t test_boxes = 0;
  for (const auto& a : test) test_boxes += a.objects.size();
  std::vector<ModelResult> results;
  vision::TrainingOptions t;
  t.k = o.k;
  if (given) {
    results.push_back(evaluate("given_model", given_name, *given, test, o));
  } else {
    // The simulator's templates as the chapter shot them: the 432 subset (osr sim templates
    // --chapter-432), converted to luminance, at the chapter's 150×110.
    const SimulatorTemplates& set = o.templates;
    results.push_back(evaluate("simulator_templates",
                               describe(set) + " (12 kinds, 3 per depression angle, 36 rotations)",
                               simulator_template_model(t.width, t.height, t.k, set), test, o));
    auto real = vision::train_eigen_model(io::templates_from_voc(train), t);
    if (!real.model) throw io::InputError(voc_dir, "", real.error);
    results.push_back(evaluate("real_crops",
                               "crops of the even-numbered photos (" +
                                   std::to_string(train.size()) + "), aligned and augmented",
                               *real.model, test, o));
  }
  PhotoDetectionReport report;
  report.data = voc_dir;
  report.protocol = given ? "all_photos" : "odd_half";
  report.photos_in_folder = all.size();
  report.test_photos = test.size();
  for (const auto& a : test)
    report.scored_photos.push_back(std::filesystem::path(a.image_path).filename().string());
  report.test_boxes = test_boxes;
  report.threshold = o.threshold;
  report.upscale = o.upscale;
  report.models = std::move(results);
  return report;
}

nlohmann::json to_json(const PhotoDetectionReport& r) {
  // The photo figures have no don't-care boxes, so no "ignored".
  auto counts = [](const vision::MatchCounts& c) {
    nlohmann::json j = counts_json(c);
    j.erase("ignored");
    return j;
  };
  const ModelResult& main = r.models.back();
  const vision::MatchCounts& headline = main.at.at(r.threshold);
  nlohmann::json models = nlohmann::json::object();
  for (const auto& m : r.models) {
    nlohmann::json sweep = nlohmann::json::array();
    for (const auto& [th, c] : m.at) {
      nlohmann::json row = counts(c);
      row["threshold"] = th;
      sweep.push_back(row);
    }
    nlohmann::json entry = counts(m.at.at(r.threshold));
    entry["trained_on"] = m.trained_on;
    entry["templates"] = m.templates;
    entry["mean_ms_per_photo"] = m.mean_ms;
    entry["sweep"] = sweep;
    models[m.name] = entry;
  }
  return {{"precision", headline.precision()},
          {"recall", headline.recall()},
          {"model", main.name},
          {"threshold", r.threshold},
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
