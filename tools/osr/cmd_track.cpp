// osr track: the detect → confirm → track → re-detect loop (CAMSHIFT on hue, ALGORITHMS.md §4)
// over a video or a folder of frames, from a model's detections or from a given first box.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "osr/draw/track_view.hpp"
#include "osr/eval/subspace_box_detector.hpp"
#include "osr/eval/track_json.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/frame_reader.hpp"
#include "osr/io/image_files.hpp"
#include "osr/vision/track_loop.hpp"

namespace osr::tools {
namespace {

namespace fs = std::filesystem;

struct TrackOptions {
  std::string input;
  std::string model;
  std::vector<double> init;  // x, y, w, h
  std::string out;
  vision::TrackLoopOptions loop;
  bool json = false;
};

// Annotated frames go to a video (.avi, MJPG) or into a folder as frame_0000.png ….
class AnnotatedOutput {
 public:
  AnnotatedOutput(const std::string& out, cv::Size size, double fps) : out_(out) {
    if (out.empty()) return;
    if (fs::path(out).extension() == ".avi") {
      if (!writer_.open(out, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps > 0 ? fps : 10, size))
        throw io::InputError(out, "", "cannot write this video");
    } else {
      std::error_code ec;
      fs::create_directories(out, ec);
      if (!fs::is_directory(out, ec)) throw io::InputError(out, "", "cannot create the folder");
    }
  }
  void write(const cv::Mat& frame, int index) {
    if (out_.empty()) return;
    if (writer_.isOpened()) {
      writer_.write(frame);
      return;
    }
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", index);
    io::write_image(frame, (fs::path(out_) / name).string());
  }

 private:
  std::string out_;
  cv::VideoWriter writer_;
};

void run(const TrackOptions& o) {
  if (o.model.empty() == o.init.empty())
    throw CLI::ValidationError("--model/--init", "give exactly one of --model and --init");
  if (!o.init.empty() && o.init.size() != 4)
    throw CLI::ValidationError("--init", "expected X,Y,W,H");
  io::FrameReader frames(o.input);
  const cv::Size size = frames.frame_size();
  std::optional<cv::Rect2d> init;
  if (!o.init.empty()) {
    init = cv::Rect2d(o.init[0], o.init[1], o.init[2], o.init[3]);
    const cv::Rect2d image(0, 0, size.width, size.height);
    if (!(init->width > 0 && init->height > 0) || (*init & image).area() < init->area())
      throw io::InputError("--init", "",
                           "box must have w, h > 0 and lie inside the " +
                               std::to_string(size.width) + "×" + std::to_string(size.height) +
                               " image");
  }
  vision::BoxDetector detector;
  if (!o.model.empty()) {
    const vision::EigenModel model = io::read_eigen_model(o.model);
    if (size.width < model.width || size.height < model.height)
      throw io::InputError(o.input, "", "frames are smaller than the model's template");
    detector = eval::subspace_box_detector(model, size);
  }
  vision::TrackLoop loop(detector, o.loop);
  AnnotatedOutput out(o.out, size, frames.fps());
  std::vector<eval::TimedLoopFrame> result;
  cv::Mat bgr;
  while (frames.next(bgr)) {
    const auto t0 = std::chrono::steady_clock::now();
    const vision::LoopFrame f = result.empty() && init ? loop.start(bgr, *init) : loop.step(bgr);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    result.push_back({f, ms});
    out.write(draw::draw_track_frame(bgr, f), f.index);
  }
  if (o.json) {
    std::printf("%s\n", eval::to_json(result).dump(1).c_str());
    return;
  }
  int tracked = 0;
  double total_ms = 0;
  for (const auto& [f, ms] : result) {
    total_ms += ms;
    tracked += f.state == vision::LoopState::kTrack;
    std::printf("%5d %-7s", f.index, vision::to_string(f.state));
    if (f.box)
      std::printf(" #%d (%.0f, %.0f, %.0f×%.0f)", f.id, f.box->x, f.box->y, f.box->width,
                  f.box->height);
    if (f.loss != vision::LossReason::kNone) std::printf(" lost: %s", to_string(f.loss));
    std::printf("  %.2f ms\n", ms);
  }
  std::printf("%s: %zu frames, %d tracked, %.2f ms per frame\n", o.input.c_str(), result.size(),
              tracked, result.empty() ? 0.0 : total_ms / result.size());
  if (!o.out.empty()) std::printf("annotated: %s\n", o.out.c_str());
}

}  // namespace

void add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand(
      "track", "Track a bottle: detect → confirm → CAMSHIFT on hue → re-detect (or from --init)");
  cmd->add_option("--input", o->input, "video file, or a folder of frames (OTB: img/0001.jpg …)")
      ->required();
  auto* model = cmd->add_option("--model", o->model, "model file from osr train (the detector)");
  cmd->add_option("--init", o->init, "first box X,Y,W,H in pixels: track without a model")
      ->delimiter(',')
      ->expected(4)
      ->excludes(model);
  cmd->add_option("--confirm-frames", o->loop.confirm_frames,
                  "consecutive detections that confirm a target")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--detect-every", o->loop.detect_every,
                  "while tracking, run the detector every this many frames")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "annotated video (.avi) or folder of PNGs");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
