#include "osr/eval/photo_cascade.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "osr/core/error.hpp"
#include "osr/eval/detect_cascade.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {
namespace {

using PhotoClock = std::chrono::steady_clock;

const std::vector<double> kPhotoConfidences = {0.1, 0.15, 0.2, 0.25, 0.3, 0.4,
                                               0.5, 0.6,  0.7, 0.8,  0.9};

// The photo's boxes in the pixels of its image as read (the VOC size may differ from it).
std::vector<cv::Rect> photo_boxes(const io::VocAnnotation& a, cv::Size image) {
  const double sx = static_cast<double>(image.width) / a.width;
  const double sy = static_cast<double>(image.height) / a.height;
  std::vector<cv::Rect> out;
  for (const io::VocObject& ob : a.objects)
    out.push_back(
        cv::Rect(cv::Rect2d(ob.box.x * sx, ob.box.y * sy, ob.box.width * sx, ob.box.height * sy)) &
        cv::Rect(0, 0, image.width, image.height));
  return out;
}

cv::Rect scaled(const cv::Rect& r, double s) {
  return cv::Rect(cv::Rect2d(r.x * s, r.y * s, r.width * s, r.height * s));
}

// Brightness and per-channel gains of at most ±jitter (channels ±jitter / 2).
cv::Mat colour_jittered(const cv::Mat& bgr, double jitter, std::mt19937_64& rng) {
  if (jitter <= 0) return bgr;
  std::uniform_real_distribution<double> u(-1, 1);
  const double gain = 1 + jitter * u(rng);
  std::vector<cv::Mat> ch;
  cv::split(bgr, ch);
  for (cv::Mat& c : ch) c.convertTo(c, CV_8U, gain * (1 + 0.5 * jitter * u(rng)));
  cv::Mat out;
  cv::merge(ch, out);
  return out;
}

}  // namespace

vision::CascadeOptions photo_cascade_options() {
  vision::CascadeOptions c;
  c.frame_width = 320;
  vision::ProposalOptions& p = c.proposals;
  p.ground_windows = {96, 320};
  p.max_side_fraction = 1.0;
  p.min_side = 12;
  p.join_sideways = true;
  c.max_detections = 3;
  c.relative_confidence = 0.7;
  c.min_confidence = 0.3;
  return c;
}

vision::VerifierOptions photo_verifier_options() {
  vision::VerifierOptions v;
  v.crop_size = 48;
  // The photo figures (docs/vision.md) were measured with the grey HOG and 14-deep trees; the
  // street's chroma HOG and depth 18 (stop 24) are not yet measured on the photos.
  v.chroma_hog = false;
  v.max_depth = 14;
  return v;
}

std::string PhotoCascadeOptions::validate() const {
  if (std::string bad = cascade.validate(); !bad.empty()) return "cascade: " + bad;
  if (std::string bad = verifier.validate(); !bad.empty()) return "verifier: " + bad;
  if (variants < 1 || variants > 8) return "variants must lie in 1 … 8";
  if (box_copies < 0) return "box_copies must be >= 0";
  if (!(box_jitter >= 0 && box_jitter < 0.5)) return "box_jitter must lie in [0, 0.5)";
  if (!(colour_jitter >= 0 && colour_jitter < 1)) return "colour_jitter must lie in [0, 1)";
  if (negatives_per_photo < 1) return "negatives_per_photo must be >= 1";
  if (mined_per_photo < 0) return "mined_per_photo must be >= 0";
  if (sim_scenes < 0) return "sim_scenes must be >= 0";
  if (std::string bad = refiner.validate(); !bad.empty()) return "refiner: " + bad;
  if (!(refine_min_iou > 0 && refine_min_iou < 1)) return "refine_min_iou must lie in (0, 1)";
  if (refined_per_photo < 0) return "refined_per_photo must be >= 0";
  return {};
}

cv::Mat dihedral_image(const cv::Mat& image, int v) {
  cv::Mat flipped, out;
  if (v >= 4)
    cv::flip(image, flipped, 1);
  else
    flipped = image;
  static constexpr cv::RotateFlags kTurn[] = {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_180,
                                              cv::ROTATE_90_COUNTERCLOCKWISE};
  if (v % 4 == 0) return v >= 4 ? flipped : image.clone();
  cv::rotate(flipped, out, kTurn[v % 4 - 1]);  // never in place: `image` is the caller's
  return out;
}

cv::Rect dihedral_box(const cv::Rect& box, cv::Size image, int v) {
  cv::Rect b = box;
  if (v >= 4) b.x = image.width - b.x - b.width;
  const int w = image.width, h = image.height;
  switch (v % 4) {
    case 1:  // (x, y) → (h − 1 − y, x)
      return {h - b.y - b.height, b.x, b.height, b.width};
    case 2:
      return {w - b.x - b.width, h - b.y - b.height, b.width, b.height};
    case 3:  // (x, y) → (y, w − 1 − x)
      return {b.y, w - b.x - b.width, b.height, b.width};
    default:
      return b;
  }
}

namespace {

// Feature rows with their labels, counted per label name.
struct SampleRows {
  cv::Mat rows;
  std::vector<int> labels;
  std::map<std::string, int> per_label;
  void add(const cv::Mat& row, vision::LitterKind kind) {
    rows.push_back(row);
    labels.push_back(static_cast<int>(kind));
    ++per_label[vision::to_string(kind)];
  }
};

// One flipped/turned, colour-jittered copy of a training photo and its proposals that miss
// every box (IoU < 0.4), kept for mining.
struct PhotoCopy {
  cv::Mat bgr;
  std::vector<cv::Rect> misses;
  std::vector<cv::Rect> proposals;  // kept for the refined boxes of the second forest
  std::vector<TrainingTruth> truth;
};

}  // namespace

PhotoCascadeTraining train_cascade_on_photos(const std::vector<io::VocAnnotation>& photos,
                                             const PhotoCascadeOptions& o) {
  require_valid(o, "train_cascade_on_photos");
  const auto t0 = PhotoClock::now();
  SampleRows samples;
  auto add = [&](const cv::Mat& bgr, const cv::Rect& box, vision::LitterKind k) {
    samples.add(vision::LitterVerifier::features(bgr, box, o.verifier), k);
  };
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto lying = vision::LitterKind::kBottleLying;
  std::size_t boxes = 0;
  std::vector<PhotoCopy> copies;
  RefinerSamples moves;
  for (const io::VocAnnotation& a : photos) {
    const cv::Mat photo = io::read_colour_image(a.image_path);
    const std::vector<cv::Rect> truth0 = photo_boxes(a, photo.size());
    boxes += a.objects.size();
    for (int v = 0; v < o.variants; ++v) {
      const cv::Mat turned = dihedral_image(photo, v);
      const double s = vision::frame_scale(o.cascade, turned.cols);
      cv::Mat img = vision::at_frame_width(turned, o.cascade);
      if (v > 0) img = colour_jittered(img, o.colour_jitter, rng);
      const cv::Rect frame(0, 0, img.cols, img.rows);
      std::vector<cv::Rect> truth;
      for (const cv::Rect& b : truth0)
        truth.push_back(scaled(dihedral_box(b, photo.size(), v), s) & frame);
      for (const cv::Rect& t : truth) {
        if (t.width < 4 || t.height < 4) continue;
        add(img, t, lying);
        for (int j = 0; j < o.box_copies; ++j) {
          const double j_ = o.box_jitter;
          const double sc = 1 + j_ * u(rng);
          const cv::Rect b =
              cv::Rect(cv::Rect2d(t.x + j_ * u(rng) * t.width, t.y + j_ * u(rng) * t.height,
                                  t.width * sc, t.height * sc)) &
              frame;
          if (b.width >= 4 && b.height >= 4) add(img, b, lying);
        }
        // The refiner also learns from the box moved and stretched well beyond the jitter.
        for (int j = 0; o.refine && j < 2; ++j) {
          const cv::Rect b = cv::Rect(vision::randomly_moved(cv::Rect2d(t), rng)) & frame;
          if (b.width >= 4 && b.height >= 4)
            moves.add(vision::LitterVerifier::descriptor(img, b, o.verifier), b, t);
        }
      }
      // Proposals on a bottle are positives as the cascade will see them; those that miss
      // every bottle are the hard negatives (soil, leaves, paving joints, shadows, pieces).
      PhotoCopy copy{img, {}, vision::litter_proposals(img, o.cascade.proposals), {}};
      for (const cv::Rect& t : truth) copy.truth.push_back({cv::Rect2d(t), lying});
      for (const cv::Rect& p : copy.proposals) {
        double best = 0;
        cv::Rect hit;
        for (const cv::Rect& t : truth)
          if (const double iou = vision::intersection_over_union(p, t); iou > best)
            best = iou, hit = t;
        if (o.refine && best >= o.refine_min_iou)
          moves.add(vision::LitterVerifier::descriptor(img, p, o.verifier), p, hit);
        if (best >= 0.6)
          add(img, p, lying);
        else if (best < 0.4)
          copy.misses.push_back(p);
      }
      std::vector<cv::Rect> negatives = copy.misses;
      std::shuffle(negatives.begin(), negatives.end(), rng);
      if (static_cast<int>(negatives.size()) > o.negatives_per_photo)
        negatives.resize(o.negatives_per_photo);
      for (const cv::Rect& n : negatives) add(img, n, vision::LitterKind::kBackground);
      if (o.mined_per_photo > 0 || o.refine) copies.push_back(std::move(copy));
    }
  }
  if (boxes == 0) throw io::InputError("", "", "no boxes in the photos to train on");
  for (int i = 0; i < o.sim_scenes; ++i) {
    const LabelledScene scene =
        labelled_street_scene(o.sim_first_seed + i, o.sim_cache_dir, o.sim_look);
    const double s = vision::frame_scale(o.cascade, scene.bgr.cols);
    const cv::Mat img = vision::at_frame_width(scene.bgr, o.cascade);
    std::vector<cv::Rect> litter;
    for (const LitterTruth& t : scene.litter) {
      const cv::Rect b = scaled(cv::Rect(t.box), s) & cv::Rect(0, 0, img.cols, img.rows);
      litter.push_back(b);
      if (t.inside && t.visible_pixels >= 0.5 * t.box.area() && b.width >= 8 && b.height >= 8)
        add(img, b, t.kind);
    }
    std::vector<cv::Rect> misses;
    for (const cv::Rect& p : vision::litter_proposals(img, o.cascade.proposals)) {
      double best = 0;
      for (const cv::Rect& t : litter) best = std::max(best, vision::intersection_over_union(p, t));
      if (best < 0.4) misses.push_back(p);
    }
    std::shuffle(misses.begin(), misses.end(), rng);
    if (static_cast<int>(misses.size()) > o.negatives_per_photo)
      misses.resize(o.negatives_per_photo);
    for (const cv::Rect& n : misses) add(img, n, vision::LitterKind::kBackground);
  }
  vision::LitterVerifier verifier =
      vision::LitterVerifier::train(samples.rows, samples.labels, o.verifier);
  vision::BoxRefiner refiner;
  if (o.refine && moves.rows.rows >= 2)
    refiner = vision::BoxRefiner::train(moves.rows, moves.boxes, moves.truths, o.refiner);
  // One round of mining: the misses the first forest likes best become negatives too, and the
  // refined boxes (a moved blob may look more like a bottle than it did) become samples.
  bool retrain = false;
  if (refiner.trained() && o.refined_per_photo > 0)
    for (const PhotoCopy& c : copies) {
      const auto scored =
          vision::score_boxes(c.bgr, c.proposals, verifier, &refiner, o.cascade.refine_from);
      const auto refined = refined_training_boxes(scored, c.truth, o.refined_per_photo, rng);
      for (const auto& [box, kind] : refined) add(c.bgr, box, kind);
      retrain = retrain || !refined.empty();
    }
  if (o.mined_per_photo > 0)
    for (const PhotoCopy& c : copies) {
      std::vector<std::pair<double, cv::Rect>> ranked;
      for (const vision::ScoredBox& m : vision::score_boxes(c.bgr, c.misses, verifier))
        if (m.verdict.confidence > 0) ranked.emplace_back(m.verdict.confidence, m.box);
      std::sort(ranked.begin(), ranked.end(),
                [](const auto& x, const auto& y) { return x.first > y.first; });
      if (static_cast<int>(ranked.size()) > o.mined_per_photo) ranked.resize(o.mined_per_photo);
      for (const auto& [conf, m] : ranked) add(c.bgr, m, vision::LitterKind::kBackground);
      retrain = true;
    }
  if (retrain) verifier = vision::LitterVerifier::train(samples.rows, samples.labels, o.verifier);
  PhotoCascadeTraining report;
  report.samples = samples.per_label;
  if (refiner.trained()) report.samples["refiner"] = moves.rows.rows;
  report.model.verifier = std::move(verifier);
  report.model.refiner = std::move(refiner);
  report.model.options = o.cascade;
  report.model.trained_on =
      std::to_string(photos.size()) + " annotated photos (" + std::to_string(boxes) + " boxes) × " +
      std::to_string(o.variants) + " flips/turns" +
      (o.sim_scenes > 0 ? " + " + std::to_string(o.sim_scenes) + " street scenes" : std::string()) +
      ", " + std::to_string(samples.labels.size()) + " samples";
  report.train_s = std::chrono::duration<double>(PhotoClock::now() - t0).count();
  return report;
}

PhotoCascadeScore score_cascade_on_photos(const vision::LitterVerifier& verifier,
                                          const vision::CascadeOptions& options,
                                          const std::vector<io::VocAnnotation>& photos,
                                          const vision::BoxRefiner* refiner) {
  require_valid(options, "score_cascade_on_photos");
  PhotoCascadeScore r;
  std::set<double> thresholds(kPhotoConfidences.begin(), kPhotoConfidences.end());
  thresholds.insert(options.min_confidence);
  std::size_t boxes = 0, covered = 0, proposals = 0;
  double ms = 0;
  for (const io::VocAnnotation& a : photos) {
    const cv::Mat photo = io::read_colour_image(a.image_path);
    std::vector<cv::Rect2d> truth;
    for (const cv::Rect& b : photo_boxes(a, photo.size())) truth.emplace_back(b);
    const auto t0 = PhotoClock::now();
    const auto scored = vision::score_proposals(photo, verifier, options, refiner);
    ms += std::chrono::duration<double, std::milli>(PhotoClock::now() - t0).count();
    proposals += scored.size();
    boxes += truth.size();
    for (const cv::Rect2d& t : truth)
      covered += std::any_of(scored.begin(), scored.end(), [&](const vision::ScoredBox& s) {
        return vision::intersection_over_union(cv::Rect2d(s.box), t) >= 0.5;
      });
    for (double th : thresholds) {
      vision::CascadeOptions at = options;
      at.min_confidence = th;
      std::vector<vision::Detection> dets;
      for (const vision::LitterDetection& d : vision::select_detections(scored, at)) {
        vision::Detection det;
        det.box = d.box;
        det.score = d.confidence;
        dets.push_back(det);
      }
      r.at[th] += vision::match_detections(dets, truth, 0.5);
    }
  }
  r.proposal_recall = boxes ? static_cast<double>(covered) / boxes : 1.0;
  r.mean_proposals = photos.empty() ? 0 : static_cast<double>(proposals) / photos.size();
  r.mean_ms = photos.empty() ? 0 : ms / photos.size();
  return r;
}

}  // namespace osr::eval
