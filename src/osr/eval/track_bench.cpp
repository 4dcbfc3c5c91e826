#include "osr/eval/track_bench.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/video/tracking.hpp>
#include <optional>

#include "osr/core/error.hpp"
#include "osr/eval/simulator_templates.hpp"
#include "osr/eval/subspace_box_detector.hpp"
#include "osr/io/head_config.hpp"
#include "osr/sim/scene.hpp"
#include "osr/sim/sequence.hpp"
#include "osr/vision/camshift_tracker.hpp"

namespace osr::eval {

std::string TrackBenchOptions::validate() const {
  if (frames < 2) return "frames must be >= 2";
  if (runs < 1) return "runs must be >= 1";
  if (const std::string e = loop.validate(); !e.empty()) return "loop: " + e;
  return {};
}

namespace {

struct BenchSequence {
  std::vector<cv::Mat> frames;  // forth and back: 0 … n−1 … 1
  cv::Rect2d first;             // the target's truth box on frame 0
};

BenchSequence bench_sequence(const TrackBenchOptions& o) {
  const geometry::HeadGeometry geo = io::default_head_geometry();
  sim::SequenceOptions so;
  so.frames = o.frames;
  BenchSequence b;
  sim::run_sequence(sim::make_street_scene(o.seed), geo, so, o.seed,
                    [&](const sim::SequenceFrame& f) {
                      b.frames.push_back(f.frame.left.clone());
                      if (f.index != 0) return;
                      for (const sim::ObjectTruth& ob : f.truth.objects)
                        if (ob.index == f.target && ob.box_left) {
                          const sim::Box& x = *ob.box_left;
                          b.first = cv::Rect2d(x[0], x[1], x[2], x[3]);
                        }
                    });
  for (int k = o.frames - 2; k >= 1; --k) b.frames.push_back(b.frames[static_cast<size_t>(k)]);
  return b;
}

// The OpenCV camshift demo's calls on the whole frame, nothing around them.
struct OpenCvCamShift {
  cv::Mat hsv, mask, hue_hist, probability;
  cv::Rect window;
  void init(const cv::Mat& bgr, const cv::Rect& box) {
    prepare(bgr);
    const cv::Mat roi = hsv(box), roi_mask = mask(box);
    const int channels[] = {0}, sizes[] = {16};
    const float range[] = {0, 180};
    const float* ranges[] = {range};
    cv::calcHist(&roi, 1, channels, roi_mask, hue_hist, 1, sizes, ranges);
    cv::normalize(hue_hist, hue_hist, 0, 255, cv::NORM_MINMAX);
    window = box;
  }
  void prepare(const cv::Mat& bgr) {
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    cv::inRange(hsv, cv::Scalar(0, 30, 10), cv::Scalar(180, 255, 255), mask);
  }
  void update(const cv::Mat& bgr) {
    prepare(bgr);
    const int channels[] = {0};
    const float range[] = {0, 180};
    const float* ranges[] = {range};
    cv::calcBackProject(&hsv, 1, channels, hue_hist, probability, ranges);
    probability &= mask;
    if (window.area() <= 1) window = cv::Rect(0, 0, bgr.cols, bgr.rows);
    cv::CamShift(probability, window,
                 cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 10, 1));
  }
};

}  // namespace

BenchReport bench_track(const TrackBenchOptions& o) {
  require_valid(o, "bench_track");
  const BenchSequence seq = bench_sequence(o);
  const cv::Size size = seq.frames.front().size();
  const vision::EigenModel model = simulator_template_model(90, 66, 20);
  const vision::BoxDetector detector = subspace_box_detector(model, size);
  BenchOptions bo;
  bo.runs = o.runs;
  BenchReport report("track", bo);
  const size_t steps = seq.frames.size();

  report.time_case("camshift_only", [&] {
    vision::CamShiftTracker t(o.loop.tracker);
    t.init(seq.frames[0], seq.first);
    for (size_t i = 1; i < steps; ++i)
      if (t.update(seq.frames[i]).lost()) t.init(seq.frames[i], seq.first);
  });
  report.time_case("track_loop", [&] {
    vision::TrackLoop loop(detector, o.loop);
    loop.start(seq.frames[0], seq.first);
    for (size_t i = 1; i < steps; ++i) loop.step(seq.frames[i]);
  });
  report.time_case("opencv_camshift_reference", [&] {
    OpenCvCamShift t;
    t.init(seq.frames[0], cv::Rect(seq.first));
    for (size_t i = 1; i < steps; ++i) t.update(seq.frames[i]);
  });
  const std::pair<const char*, cv::Ptr<cv::Tracker> (*)()> peers[] = {
      {"opencv_csrt", [] { return cv::Ptr<cv::Tracker>(cv::TrackerCSRT::create()); }},
      {"opencv_kcf", [] { return cv::Ptr<cv::Tracker>(cv::TrackerKCF::create()); }}};
  for (const auto& [name, make] : peers)
    report.time_case(name, [&, make = make] {
      cv::Ptr<cv::Tracker> t = make();
      t->init(seq.frames[0], cv::Rect(seq.first));
      cv::Rect b;
      for (size_t i = 1; i < steps; ++i) t->update(seq.frames[i], b);
    });
  report.add_ratio("track_loop", "opencv_camshift_reference");
  report.add_ratio("opencv_csrt", "track_loop");
  report.add_ratio("opencv_kcf", "track_loop");
  report.add_ratio("camshift_only", "opencv_camshift_reference");
  report.add_figure("frames_per_run", static_cast<double>(steps));
  report.add_figure("frame_width", size.width);
  report.add_figure("frame_height", size.height);
  report.add_figure("detect_every", o.loop.detect_every);
  return report;
}

}  // namespace osr::eval
