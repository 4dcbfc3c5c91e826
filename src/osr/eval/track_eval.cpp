#include "osr/eval/track_eval.hpp"

#include <map>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/eval/simulator_templates.hpp"
#include "osr/eval/subspace_box_detector.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/frame_reader.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/sequence.hpp"

namespace osr::eval {

std::string TrackEvalOptions::validate() const {
  if (sequences < 1) return "sequences must be >= 1";
  if (frames < 2) return "frames must be >= 2";
  if (min_visible_pixels < 0) return "min_visible_pixels must be >= 0";
  if (!(min_iou > 0 && min_iou <= 1)) return "min_iou must lie in (0, 1]";
  if (template_width < 4 || template_height < 4 || k < 1) return "bad template size or k";
  if (const std::string e = loop.validate(); !e.empty()) return "loop: " + e;
  return {};
}

namespace {

constexpr const char* kLoop = "track_loop";

std::string loop_protocol(const std::string& detector) {
  return "from the first visible truth box; CAMSHIFT on hue, loss rules, re-detection with " +
         detector + "; never re-initialised from the truth";
}

// The loop and the peers, run side by side over the frames of one sequence.
class SideBySide {
 public:
  SideBySide(const TrackEvalOptions& o, const vision::BoxDetector& detector,
             const std::string& detector_name)
      : o_(o), detector_(detector) {
    scorers_.emplace_back(kLoop, loop_protocol(detector_name), o.min_iou);
    if (o.peers)
      for (Peer p : {Peer::kCsrt, Peer::kKcf})
        scorers_.emplace_back(to_string(p), peer_protocol(), o.min_iou);
  }
  void begin_sequence() {
    runners_.clear();
    runners_.push_back(make_loop_runner(detector_, o_.loop));
    if (o_.peers)
      for (Peer p : {Peer::kCsrt, Peer::kKcf}) runners_.push_back(make_peer_runner(p));
    for (TrackScorer& s : scorers_) s.begin_sequence();
  }
  // Returns the loop's frame.
  ScoredFrame add(const TruthFrame& frame) {
    ScoredFrame loop;
    for (size_t k = 0; k < runners_.size(); ++k) {
      const ScoredFrame f = runners_[k]->step(frame);
      scorers_[k].add(f);
      if (k == 0) loop = f;
    }
    return loop;
  }
  std::vector<TrackFigures> figures() const {
    std::vector<TrackFigures> f;
    for (const TrackScorer& s : scorers_) f.push_back(s.figures());
    return f;
  }

 private:
  const TrackEvalOptions& o_;
  const vision::BoxDetector& detector_;
  std::vector<TrackScorer> scorers_;
  std::vector<std::unique_ptr<SequenceRunner>> runners_;
};

double first_box_hue_fraction(const cv::Mat& bgr, const cv::Rect2d& box,
                              const vision::HueModelOptions& hue) {
  const cv::Rect r = cv::Rect(box) & cv::Rect({0, 0}, bgr.size());
  if (r.area() == 0) return 0;
  cv::Mat hsv;
  cv::cvtColor(bgr(r), hsv, cv::COLOR_BGR2HSV);
  return vision::make_hue_model(hsv, {0, 0, r.width, r.height}, hue).hue_fraction;
}

}  // namespace

TrackEvalReport evaluate_tracking_on_simulation(const TrackEvalOptions& o) {
  require_valid(o, "evaluate_tracking_on_simulation");
  const geometry::HeadGeometry geo = io::default_head_geometry();
  TrackEvalReport r;
  r.loop_detector = "no detector (colour only)";
  vision::BoxDetector detector;
  if (o.detector) {
    const vision::EigenModel model =
        simulator_template_model(o.template_width, o.template_height, o.k);
    detector =
        subspace_box_detector(model, {geo.left_intrinsics.width, geo.left_intrinsics.height});
    r.loop_detector = "the eigenspace detector (simulator chapter templates " +
                      std::to_string(o.template_width) + "×" + std::to_string(o.template_height) +
                      ", K " + std::to_string(o.k) + ", R_th 0.7)";
  }
  SideBySide run(o, detector, r.loop_detector);
  sim::SequenceOptions so;
  so.frames = o.frames;
  std::map<std::string, TrackScorer> kind_scorers;
  std::map<std::string, std::pair<int, double>> kind_hue;  // sequences, Σ hue fraction
  for (int k = 0; k < o.sequences; ++k) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(k);
    run.begin_sequence();
    TrackScorer* by_kind = nullptr;
    sim::run_sequence(
        sim::make_street_scene(seed), geo, so, seed, [&](const sim::SequenceFrame& f) {
          TruthFrame t{f.frame.left, std::nullopt, false};
          std::string kind;
          for (const sim::ObjectTruth& ob : f.truth.objects)
            if (ob.index == f.target && ob.box_left) {
              const sim::Box& b = *ob.box_left;
              t.truth = cv::Rect2d(b[0], b[1], b[2], b[3]);
              t.visible = ob.visible_pixels_left >= o.min_visible_pixels;
              kind = ob.kind_name;
            }
          if (!by_kind && t.visible && t.truth) {
            by_kind = &kind_scorers.try_emplace(kind, kind, "", o.min_iou).first->second;
            by_kind->begin_sequence();
            kind_hue[kind].first += 1;
            kind_hue[kind].second += first_box_hue_fraction(t.bgr, *t.truth, o.loop.tracker.hue);
          }
          const ScoredFrame loop = run.add(t);
          if (by_kind) by_kind->add(loop);
        });
  }
  r.trackers = run.figures();
  for (const auto& [kind, scorer] : kind_scorers)
    r.by_kind.push_back({kind, kind_hue[kind].first, kind_hue[kind].second / kind_hue[kind].first,
                         scorer.figures().success_rate});
  r.data =
      "simulated driving sequences (street scenes, robot driving toward the nearest litter "
      "at 0.3 m/s, pedestrians crossing), left camera 640×480, 10 frames/s";
  r.sequences = o.sequences;
  r.first_seed = o.first_seed;
  r.frames = o.frames;
  return r;
}

TrackEvalReport evaluate_tracking_on_otb(const std::string& dir, const TrackEvalOptions& o,
                                         const vision::BoxDetector& detector) {
  require_valid(o, "evaluate_tracking_on_otb");
  const auto truth_path = io::otb_groundtruth_path(dir);
  if (!truth_path) throw io::InputError(dir, "", "no groundtruth_rect.txt (OTB layout)");
  const std::vector<cv::Rect2d> boxes = io::read_otb_groundtruth(*truth_path);
  io::FrameReader reader(dir);
  TrackEvalReport r;
  r.loop_detector = detector ? "the given model's detector" : "no detector (colour only)";
  SideBySide run(o, detector, r.loop_detector);
  run.begin_sequence();
  cv::Mat bgr;
  size_t n = 0;
  while (n < boxes.size() && reader.next(bgr)) run.add({bgr, boxes[n++], true});
  r.trackers = run.figures();
  r.data = dir + " (OTB layout, " + std::to_string(n) + " frames with truth)";
  r.sequences = 1;
  r.frames = static_cast<int>(n);
  return r;
}

nlohmann::json to_json(const TrackEvalReport& r) {
  nlohmann::json trackers = nlohmann::json::array();
  for (const TrackFigures& f : r.trackers) trackers.push_back(to_json(f));
  nlohmann::json j = to_json(r.trackers.front());
  j["what"] = "track";
  j["data"] = r.data;
  j["sequences"] = r.sequences;
  j["first_seed"] = r.first_seed;
  j["frames_per_sequence"] = r.frames;
  j["loop_detector"] = r.loop_detector;
  j["trackers"] = trackers;
  nlohmann::json kinds = nlohmann::json::array();
  for (const KindFigures& k : r.by_kind)
    kinds.push_back({{"kind", k.kind},
                     {"sequences", k.sequences},
                     {"hue_fraction", k.hue_fraction},
                     {"success_rate", k.success_rate}});
  if (!r.by_kind.empty()) j["by_target_kind"] = kinds;
  return j;
}

}  // namespace osr::eval
