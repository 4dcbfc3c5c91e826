#include "osr/eval/detect_cascade.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>

#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/error.hpp"
#include "osr/eval/detect_scenes.hpp"
#include "osr/io/atomic_file.hpp"
#include "osr/io/head_config.hpp"
#include "osr/io/image_files.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::eval {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

vision::LitterKind kind_of(const sim::ObjectTruth& ob) {
  if (ob.cls == sim::LitterClass::kCan) return vision::LitterKind::kCan;
  return ob.standing ? vision::LitterKind::kBottleStanding : vision::LitterKind::kBottleLying;
}

LabelledScene from_capture(std::uint64_t seed, const StreetCapture& c) {
  LabelledScene s;
  s.seed = seed;
  s.light = c.truth.lighting;
  s.bgr = c.bgr;
  const cv::Size image = c.bgr.size();
  for (const sim::ObjectTruth& ob : c.truth.objects) {
    if (!ob.box_left) continue;
    const sim::Box& b = *ob.box_left;
    LitterTruth t;
    t.box = cv::Rect2d(b[0], b[1], b[2], b[3]);
    t.kind = kind_of(ob);
    t.distance_m = std::hypot(ob.centre_robot.x(), ob.centre_robot.y());
    t.centre_robot = ob.centre_robot;
    t.visible_pixels = ob.visible_pixels_left;
    t.inside =
        b[0] >= 1 && b[1] >= 1 && b[0] + b[2] <= image.width - 1 && b[1] + b[3] <= image.height - 1;
    s.litter.push_back(t);
  }
  for (const auto& p : c.truth.pedestrians)
    if (p.box_left) {
      const sim::Box& b = *p.box_left;
      s.pedestrians.emplace_back(b[0], b[1], b[2], b[3]);
    }
  return s;
}

nlohmann::json scene_json(const LabelledScene& s) {
  nlohmann::json litter = nlohmann::json::array(), people = nlohmann::json::array();
  for (const LitterTruth& t : s.litter)
    litter.push_back(
        {{"box", {t.box.x, t.box.y, t.box.width, t.box.height}},
         {"kind", static_cast<int>(t.kind)},
         {"distance_m", t.distance_m},
         {"centre_robot", {t.centre_robot.x(), t.centre_robot.y(), t.centre_robot.z()}},
         {"visible_pixels", t.visible_pixels},
         {"inside", t.inside}});
  for (const cv::Rect2d& p : s.pedestrians) people.push_back({p.x, p.y, p.width, p.height});
  return {{"seed", s.seed}, {"light", s.light}, {"litter", litter}, {"pedestrians", people}};
}

// The cached scene, or nullopt when the cache lacks it or holds something unreadable.
std::optional<LabelledScene> read_cached(std::uint64_t seed, const std::string& stem) {
  std::ifstream f(stem + ".json");
  if (!f) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    LabelledScene s;
    s.seed = seed;
    s.light = j.at("light").get<std::string>();
    for (const auto& t : j.at("litter")) {
      LitterTruth lt;
      const auto b = t.at("box").get<std::vector<double>>();
      if (b.size() != 4) return std::nullopt;
      lt.box = cv::Rect2d(b[0], b[1], b[2], b[3]);
      lt.kind = static_cast<vision::LitterKind>(t.at("kind").get<int>());
      lt.distance_m = t.at("distance_m").get<double>();
      if (t.contains("centre_robot")) {
        const auto c = t.at("centre_robot").get<std::vector<double>>();
        if (c.size() != 3) return std::nullopt;
        lt.centre_robot = Eigen::Vector3d(c[0], c[1], c[2]);
      }
      lt.visible_pixels = t.at("visible_pixels").get<int>();
      lt.inside = t.at("inside").get<bool>();
      s.litter.push_back(lt);
    }
    for (const auto& p : j.at("pedestrians")) {
      const auto b = p.get<std::vector<double>>();
      if (b.size() != 4) return std::nullopt;
      s.pedestrians.emplace_back(b[0], b[1], b[2], b[3]);
    }
    s.bgr = cv::imread(stem + ".png", cv::IMREAD_COLOR);
    if (s.bgr.empty()) return std::nullopt;
    return s;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace

LabelledScene labelled_scene(std::uint64_t seed, const StreetCapture& capture) {
  return from_capture(seed, capture);
}

LabelledScene labelled_street_scene(std::uint64_t seed, const std::string& cache_dir,
                                    const StreetLook& look) {
  const std::string stem =
      cache_dir.empty()
          ? ""
          : (std::filesystem::path(cache_dir) / ("street_" + std::to_string(seed) + look.tag()))
                .string();
  if (!stem.empty())
    if (auto cached = read_cached(seed, stem)) return std::move(*cached);
  static const geometry::HeadGeometry geo = io::default_head_geometry();
  LabelledScene s = from_capture(seed, capture_street_scene(seed, geo, false, look));
  if (!stem.empty()) {
    std::filesystem::create_directories(cache_dir);
    io::write_image(s.bgr, stem + ".png");
    io::write_file_atomically(stem + ".json", scene_json(s).dump());
  }
  return s;
}

std::string CascadeTrainingOptions::validate() const {
  if (scenes < 1) return "scenes must be >= 1";
  if (std::string bad = look.validate(); !bad.empty()) return "look: " + bad;
  if (std::string bad = verifier.validate(); !bad.empty()) return "verifier: " + bad;
  if (std::string bad = cascade.validate(); !bad.empty()) return "cascade: " + bad;
  if (negatives_per_scene < 1) return "negatives_per_scene must be >= 1";
  for (size_t k = 1; k < copies_per_kind.size(); ++k)
    if (copies_per_kind[k] < 1) return "copies_per_kind must be >= 1 for every litter kind";
  if (!(max_distance_m > 0)) return "max_distance_m must be > 0";
  if (std::string bad = refiner.validate(); !bad.empty()) return "refiner: " + bad;
  if (!(refine_min_iou > 0 && refine_min_iou < 1)) return "refine_min_iou must lie in (0, 1)";
  if (refined_samples_per_scene < 0) return "refined_samples_per_scene must be >= 0";
  return {};
}

void RefinerSamples::add(const cv::Mat& row, const cv::Rect& box, const cv::Rect2d& truth) {
  rows.push_back(row);
  boxes.emplace_back(box);
  truths.push_back(truth);
}

std::vector<std::pair<cv::Rect, vision::LitterKind>> refined_training_boxes(
    const std::vector<vision::ScoredBox>& scored, const std::vector<TrainingTruth>& truths, int max,
    std::mt19937_64& rng) {
  std::vector<std::pair<cv::Rect, vision::LitterKind>> out;
  for (const vision::ScoredBox& b : scored) {
    if (b.refined_from < 0) continue;
    double best = 0;
    const TrainingTruth* hit = nullptr;
    for (const TrainingTruth& t : truths)
      if (const double iou = vision::intersection_over_union(b.box, t.box); iou > best)
        best = iou, hit = &t;
    if (best >= 0.6 && hit->kind)
      out.emplace_back(b.box, *hit->kind);
    else if (best < 0.4 && b.verdict.confidence > 0)
      out.emplace_back(b.box, vision::LitterKind::kBackground);
  }
  std::shuffle(out.begin(), out.end(), rng);
  if (static_cast<int>(out.size()) > max) out.resize(static_cast<size_t>(std::max(0, max)));
  return out;
}

CascadeTrainingReport train_cascade_on_scenes(const CascadeTrainingOptions& o) {
  require_valid(o, "train_cascade_on_scenes");
  CascadeTrainingReport report;
  cv::Mat rows;
  std::vector<int> labels;
  auto add = [&](const cv::Mat& bgr, const cv::Rect& box, vision::LitterKind k) {
    rows.push_back(vision::LitterVerifier::features(bgr, box, o.verifier));
    labels.push_back(static_cast<int>(k));
    ++report.samples[vision::to_string(k)];
  };
  RefinerSamples moves;
  auto add_refinement = [&](const cv::Mat& bgr, const cv::Rect& box, const cv::Rect2d& truth) {
    moves.add(vision::LitterVerifier::descriptor(bgr, box, o.verifier), box, truth);
  };
  double render_s = 0;
  // Kept for the second forest: each scene with its proposals.
  std::vector<std::pair<LabelledScene, std::vector<cv::Rect>>> scenes;
  for (int i = 0; i < o.scenes; ++i) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(i);
    const auto t0 = Clock::now();
    LabelledScene s = labelled_street_scene(seed, o.cache_dir, o.look);
    render_s += seconds_since(t0);
    const cv::Rect frame(0, 0, s.bgr.cols, s.bgr.rows);
    std::mt19937_64 rng(seed);
    // Positives: the truth boxes of litter seen well enough, and jittered copies.
    std::uniform_real_distribution<double> jitter(-0.06, 0.06);
    for (const LitterTruth& t : s.litter) {
      if (!t.inside || t.distance_m > o.max_distance_m) continue;
      if (t.visible_pixels < 40 || t.visible_pixels < 0.3 * t.box.area()) continue;
      for (int j = 0; j < o.copies_per_kind[static_cast<size_t>(t.kind)]; ++j) {
        const double dx = j ? jitter(rng) * t.box.width : 0,
                     dy = j ? jitter(rng) * t.box.height : 0;
        const double sc = j ? 1 + jitter(rng) : 1;
        const cv::Rect box =
            cv::Rect(cv::Rect2d(t.box.x + dx, t.box.y + dy, t.box.width * sc, t.box.height * sc)) &
            frame;
        if (box.width >= 4 && box.height >= 4) add(s.bgr, box, t.kind);
      }
      // The refiner also learns from the box moved and stretched well beyond the jitter.
      for (int j = 0; o.refine && j < 2; ++j) {
        const cv::Rect box = cv::Rect(vision::randomly_moved(t.box, rng)) & frame;
        if (box.width >= 4 && box.height >= 4) add_refinement(s.bgr, box, t.box);
      }
    }
    // Proposals: those on litter are positives, the rest hard negatives (legs, leaves, paper,
    // kerbs, shadows, loose boxes around litter and its shadow).
    std::vector<cv::Rect> negatives;
    std::vector<cv::Rect> proposals = vision::litter_proposals(s.bgr, o.cascade.proposals);
    for (const cv::Rect& p : proposals) {
      double best = 0;
      const LitterTruth* hit = nullptr;
      for (const LitterTruth& t : s.litter) {
        const double iou = vision::intersection_over_union(p, t.box);
        if (iou > best) best = iou, hit = &t;
      }
      const bool positive = hit && hit->inside && hit->distance_m <= o.max_distance_m;
      if (o.refine && positive && best >= o.refine_min_iou) add_refinement(s.bgr, p, hit->box);
      if (best >= 0.6 && positive)
        add(s.bgr, p, hit->kind);
      else if (best < 0.4)
        negatives.push_back(p);
    }
    std::shuffle(negatives.begin(), negatives.end(), rng);
    if (static_cast<int>(negatives.size()) > o.negatives_per_scene)
      negatives.resize(o.negatives_per_scene);
    for (const cv::Rect& n : negatives) add(s.bgr, n, vision::LitterKind::kBackground);
    if (o.refine && o.refined_samples_per_scene > 0)
      scenes.emplace_back(std::move(s), std::move(proposals));
  }
  const auto t1 = Clock::now();
  // The first verifier only picks the boxes the refiner moves for the second: a forest (without
  // the CNN, which would double the training) does that as well as it did before the CNN.
  const bool second = o.refine && o.refined_samples_per_scene > 0;
  vision::VerifierOptions first = o.verifier;
  if (second && first.classifier == "rtrees_cnn") first.classifier = "rtrees";
  report.model.verifier = vision::LitterVerifier::train(
      first.classifier == o.verifier.classifier
          ? rows
          : rows.colRange(0, vision::LitterVerifier::feature_length(first)).clone(),
      labels, first);
  if (o.refine && moves.rows.rows >= 2) {
    report.model.refiner =
        vision::BoxRefiner::train(moves.rows, moves.boxes, moves.truths, o.refiner);
    report.samples["refiner"] = moves.rows.rows;
  }
  // The cascade scores the refined boxes too, and a background blob moved by the refiner can
  // look more like litter than it did: a second forest learns from the refined boxes of the
  // training scenes (on litter: positives; elsewhere: hard negatives).
  if (report.model.refiner.trained() && !scenes.empty()) {
    for (const auto& [s, proposals] : scenes) {
      std::mt19937_64 rng(s.seed + 7919);
      std::vector<TrainingTruth> truths;
      for (const LitterTruth& t : s.litter)
        truths.push_back({t.box, t.inside && t.distance_m <= o.max_distance_m
                                     ? std::optional<vision::LitterKind>(t.kind)
                                     : std::nullopt});
      const auto scored = vision::score_boxes(s.bgr, proposals, report.model.verifier,
                                              &report.model.refiner, o.cascade.refine_from);
      for (const auto& [box, kind] :
           refined_training_boxes(scored, truths, o.refined_samples_per_scene, rng))
        add(s.bgr, box, kind);
    }
    report.model.verifier = vision::LitterVerifier::train(rows, labels, o.verifier);
  }
  if (report.model.verifier.options().classifier != o.verifier.classifier)  // no second round
    report.model.verifier = vision::LitterVerifier::train(rows, labels, o.verifier);
  report.train_s = seconds_since(t1);
  report.render_s = render_s;
  report.model.options = o.cascade;
  report.model.trained_on = "simulated street scenes, seeds " + std::to_string(o.first_seed) + "–" +
                            std::to_string(o.first_seed + o.scenes - 1) +
                            (o.look.plain() ? "" : " (" + o.look.tag().substr(1) + ")") + " (" +
                            std::to_string(labels.size()) + " samples)";
  return report;
}

std::string CascadeEvalOptions::validate() const {
  if (scenes < 1) return "scenes must be >= 1";
  if (std::string bad = look.validate(); !bad.empty()) return "look: " + bad;
  if (min_visible_pixels < 0) return "min_visible_pixels must be >= 0";
  if (std::string bad = fusion.validate(); !bad.empty()) return "fusion: " + bad;
  return {};
}

namespace {

struct Band {
  const char* name;
  double lo, hi;
};
constexpr Band kBands[] = {{"0.5-1", 0.5, 1.0}, {"1-2", 1.0, 2.0}, {"2-4", 2.0, 4.0}};

// What became of one object to find (CascadeSlice::fate); `kind`: the slice's, if one.
const char* fate_of(const cv::Rect2d& f, const std::vector<vision::Detection>& dets,
                    const std::vector<vision::ScoredBox>& scored, double min_confidence,
                    std::optional<vision::LitterKind> kind) {
  for (const vision::Detection& d : dets)
    if (vision::intersection_over_union(d.box, f) >= 0.5) return "found";
  double best_iou = 0, best_confidence = 0;
  bool right_kind = !kind;
  for (const vision::ScoredBox& p : scored) {
    const double iou = vision::intersection_over_union(p.box, f);
    best_iou = std::max(best_iou, iou);
    if (iou < 0.5) continue;
    best_confidence = std::max(best_confidence, p.verdict.confidence);
    if (p.verdict.confidence >= min_confidence && kind && p.verdict.kind == *kind)
      right_kind = true;
  }
  if (best_iou < 0.3) return "no_proposal";
  if (best_iou < 0.5) return "proposal_loose";
  if (best_confidence < min_confidence) return "verifier_rejects";
  return right_kind ? "suppressed" : "wrong_kind";
}

// Scores detections against the truth boxes chosen by `wanted` (the rest don't care).
template <typename Wanted>
void score(CascadeSlice& slice, const LabelledScene& s, const std::vector<vision::Detection>& dets,
           const std::vector<vision::ScoredBox>& scored, double min_confidence,
           const CascadeEvalOptions& o, Wanted wanted,
           std::optional<vision::LitterKind> kind = std::nullopt) {
  std::vector<cv::Rect2d> find, dont_care = s.pedestrians;
  for (const LitterTruth& t : s.litter) {
    const bool seen = t.inside && t.visible_pixels >= o.min_visible_pixels;
    (seen && wanted(t) ? find : dont_care).push_back(t.box);
  }
  slice.counts += vision::match_detections(dets, find, 0.5, dont_care);
  for (const cv::Rect2d& f : find) {
    ++slice.to_find;
    for (const vision::ScoredBox& p : scored)
      if (vision::intersection_over_union(p.box, f) >= 0.5) {
        slice.proposal_recall += 1;
        break;
      }
    if (!scored.empty()) ++slice.fate[fate_of(f, dets, scored, min_confidence, kind)];
  }
}

std::vector<vision::Detection> as_detections(const std::vector<vision::LitterDetection>& in,
                                             std::optional<vision::LitterKind> only) {
  std::vector<vision::Detection> out;
  for (const auto& d : in) {
    if (only && d.kind != *only) continue;
    vision::Detection det;
    det.box = det.window = d.box;
    det.score = d.confidence;
    out.push_back(det);
  }
  return out;
}

}  // namespace

void score_split_by_class(CascadeSlice& total, std::map<std::string, CascadeSlice>& by_class,
                          const LabelledScene& s, const std::vector<vision::LitterDetection>& found,
                          const std::vector<vision::ScoredBox>& scored, double min_confidence,
                          const CascadeEvalOptions& o,
                          const std::function<bool(const LitterTruth&)>& wanted) {
  score(total, s, as_detections(found, std::nullopt), scored, min_confidence, o, wanted);
  for (const vision::LitterKind k : {vision::LitterKind::kBottleLying,
                                     vision::LitterKind::kBottleStanding, vision::LitterKind::kCan})
    score(
        by_class[vision::to_string(k)], s, as_detections(found, k), scored, min_confidence, o,
        [&](const LitterTruth& t) { return wanted(t) && t.kind == k; }, k);
}

std::vector<vision::LrfBody> measured_bodies(const PointGrid& scan,
                                             const geometry::HeadGeometry& geo,
                                             std::uint64_t seed) {
  cloud::ScanMeasurementOptions measure;
  measure.psf.viewpoint = measure.rht.viewpoint = geo.kinematics.pivot_in_robot;
  measure.seed = seed;
  std::vector<vision::LrfBody> bodies;
  for (const cloud::ScanObject& ob : cloud::measure_scan(scan, measure).objects)
    bodies.push_back({ob.posture.center, ob.posture.axis, ob.posture.length, ob.posture.radius});
  return bodies;
}

namespace {

// The scene again with its tilt scan; the fused cascade and the camera's alone scored on the
// litter inside the LRF's reach; the 3-D centres of the fused detections against the truth.
template <typename Near>
void score_fused(CascadeSceneReport& r, const LabelledScene& cached,
                 const vision::LitterCascadeModel& model,
                 const std::vector<vision::ScoredBox>& scored,
                 const std::vector<vision::LitterDetection>& camera, const CascadeEvalOptions& o,
                 Near near) {
  static const geometry::HeadGeometry geo = io::default_head_geometry();
  const StreetCapture c = capture_street_scene(cached.seed, geo, true, o.look);
  OSR_CHECK(cv::norm(c.bgr, cached.bgr, cv::NORM_INF) == 0,
            "score_fused: the scene rendered again differs from the cached one");
  const auto bodies = measured_bodies(*c.scan, geo, cached.seed);
  const vision::FusionScores fs =
      vision::score_with_bodies(c.bgr, model.verifier, model.options, bodies, *c.scan, geo,
                                c.truth.angles, o.fusion, &model.refiner);
  const auto fused = vision::confirm_with_bodies(fs, bodies, model.options, o.fusion);
  const std::vector<cv::Point2f>& reach = fs.reach;
  auto in_reach = [&](const LitterTruth& t) {
    return near(t) && vision::foot_inside_reach(reach, t.box);
  };
  std::vector<vision::LitterDetection> fused_dets;
  for (const auto& f : fused) fused_dets.push_back(f.detection);
  if (!r.camera_in_reach) r.camera_in_reach.emplace(), r.fused_in_reach.emplace();
  const double th = model.options.min_confidence;
  score_split_by_class(*r.camera_in_reach, r.camera_in_reach_by_class, cached, camera, scored, th,
                       o, in_reach);
  score_split_by_class(*r.fused_in_reach, r.fused_in_reach_by_class, cached, fused_dets, fs.scored,
                       th, o, in_reach);
  for (const LitterTruth& t : cached.litter) {
    if (!in_reach(t)) continue;
    for (const auto& f : fused)
      if (f.centre_robot && vision::intersection_over_union(f.detection.box, t.box) >= 0.5) {
        r.centre_errors_mm.push_back(1000 * (*f.centre_robot - t.centre_robot).norm());
        break;
      }
  }
}

}  // namespace

CascadeSceneReport evaluate_cascade_on_scenes(const vision::LitterCascadeModel& model,
                                              const std::string& model_name,
                                              const CascadeEvalOptions& o) {
  require_valid(o, "evaluate_cascade_on_scenes");
  CascadeSceneReport r;
  r.scenes = o.scenes;
  r.first_seed = o.first_seed;
  r.look = o.look;
  r.model = model_name;
  r.min_confidence = model.options.min_confidence;
  r.to_find = "litter (bottles lying and standing, cans) wholly in the image, >= " +
              std::to_string(o.min_visible_pixels) +
              " visible pixels; headline 0.5-2 m; everything else and pedestrians don't care";
  auto near = [](const LitterTruth& t) { return t.distance_m >= 0.5 && t.distance_m <= 2.0; };
  double ms = 0, proposals_total = 0;
  for (int i = 0; i < o.scenes; ++i) {
    const LabelledScene s = labelled_street_scene(o.first_seed + i, o.cache_dir, o.look);
    const auto t0 = Clock::now();
    const auto scored = vision::score_proposals(s.bgr, model);
    const auto found = vision::select_detections(scored, model.options);
    ms += 1000 * seconds_since(t0);
    {
      vision::CascadeOptions low = model.options;
      low.min_confidence = 0.2;
      const auto loose = vision::select_detections(scored, low);
      for (double th : {0.2, 0.3, 0.4, 0.5, 0.55, 0.6, 0.65, 0.7, 0.8}) {
        std::vector<vision::LitterDetection> kept;
        for (const auto& d : loose)
          if (d.confidence >= th) kept.push_back(d);
        CascadeSlice slice;
        score(slice, s, as_detections(kept, std::nullopt), {}, th, o, near);
        r.sweep[th] += slice.counts;
      }
    }
    proposals_total += scored.size();
    if (o.on_scene) o.on_scene(s, scored, found);
    const double th = model.options.min_confidence;
    const auto all = as_detections(found, std::nullopt);
    score_split_by_class(r.headline, r.by_class, s, found, scored, th, o, near);
    score(r.by_light[s.light], s, all, scored, th, o, near);
    for (const Band& b : kBands)
      score(r.by_distance[b.name], s, all, scored, th, o,
            [&](const LitterTruth& t) { return t.distance_m >= b.lo && t.distance_m < b.hi; });
    if (o.fuse) score_fused(r, s, model, scored, found, o, near);
  }
  auto finish = [](CascadeSlice& c) {
    c.proposal_recall = c.to_find ? c.proposal_recall / c.to_find : 1.0;
  };
  finish(r.headline);
  for (auto* m : {&r.by_class, &r.by_light, &r.by_distance, &r.camera_in_reach_by_class,
                  &r.fused_in_reach_by_class})
    for (auto& [name, c] : *m) finish(c);
  for (auto* c : {&r.camera_in_reach, &r.fused_in_reach})
    if (*c) finish(**c);
  std::vector<double>& e = r.centre_errors_mm;
  std::sort(e.begin(), e.end());
  if (!e.empty()) {
    auto at = [&](double q) {
      return e[std::min(e.size() - 1, static_cast<size_t>(q * e.size()))];
    };
    r.centre_error_mm_median = at(0.5);
    r.centre_error_mm_p90 = at(0.9);
  }
  r.centres_within_30_mm =
      static_cast<int>(std::count_if(e.begin(), e.end(), [](double x) { return x <= 30; }));
  r.mean_ms_per_frame = ms / o.scenes;
  r.mean_proposals = proposals_total / o.scenes;
  return r;
}

namespace {

template <typename Slice, typename Group>
nlohmann::json fused_json(const CascadeSceneReport& r, Slice slice, Group group) {
  if (!r.fused_in_reach) return nullptr;
  auto number = [](const std::optional<double>& x) -> nlohmann::json {
    return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
  };
  return {{"to_find", "0.5-2 m litter of the headline whose box foot lies inside the LRF's reach"},
          {"camera_only", slice(*r.camera_in_reach)},
          {"fused", slice(*r.fused_in_reach)},
          {"camera_only_by_class", group(r.camera_in_reach_by_class)},
          {"fused_by_class", group(r.fused_in_reach_by_class)},
          {"centres", r.centre_errors_mm.size()},
          {"centre_error_mm_median", number(r.centre_error_mm_median)},
          {"centre_error_mm_p90", number(r.centre_error_mm_p90)},
          {"centres_within_30_mm", r.centres_within_30_mm}};
}

}  // namespace

nlohmann::json to_json(const CascadeSceneReport& r) {
  auto slice = [](const CascadeSlice& c) {
    nlohmann::json j = counts_json(c.counts);
    j["to_find"] = c.to_find;
    j["proposal_recall"] = c.proposal_recall;
    j["fate"] = c.fate;
    return j;
  };
  auto group = [&](const std::map<std::string, CascadeSlice>& m) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, c] : m) j[name] = slice(c);
    return j;
  };
  return {{"what", "detect"},
          {"method", "cascade"},
          {"data", kStreetSceneData},
          {"street", {{"worn_share", r.look.worn_share}, {"rough_ground", r.look.rough_ground}}},
          {"scenes", r.scenes},
          {"first_seed", r.first_seed},
          {"model", r.model},
          {"to_find", r.to_find},
          {"iou", 0.5},
          {"precision", r.headline.counts.precision()},
          {"recall", r.headline.counts.recall()},
          {"proposal_recall", r.headline.proposal_recall},
          {"headline", slice(r.headline)},
          {"by_class", group(r.by_class)},
          {"by_light", group(r.by_light)},
          {"by_distance", group(r.by_distance)},
          {"confidence_sweep",
           [&] {
             nlohmann::json j = nlohmann::json::array();
             for (const auto& [th, c] : r.sweep) {
               nlohmann::json row = counts_json(c);
               row["min_confidence"] = th;
               j.push_back(row);
             }
             return j;
           }()},
          {"min_confidence", r.min_confidence},
          {"mean_ms_per_frame", r.mean_ms_per_frame},
          {"mean_proposals", r.mean_proposals},
          {"fused", fused_json(r, slice, group)}};
}

}  // namespace osr::eval
