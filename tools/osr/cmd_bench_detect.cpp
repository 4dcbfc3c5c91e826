// osr bench detect: the eigenspace detector beside brute-force matchTemplate and the FFT lower
// bound, on the same 640×480 frames, in one run (issue 5).

#include <cstdio>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>

#include "commands.hpp"
#include "osr/eval/cascade_bench.hpp"
#include "osr/eval/detect_bench.hpp"
#include "osr/eval/detect_cascade.hpp"
#include "osr/io/cascade_model_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/io/template_folder.hpp"
#include "osr/synthetic/synthetic_bottles.hpp"

namespace osr::tools {
namespace {

struct BenchDetectOptions {
  std::string templates_dir;
  std::string photos_dir;
  std::string save_frames;
  int frames = 3;
  int k = 20;
  int threads = 2;
  int runs = 7;
  bool json = false;
  std::string cascade_model;  // time the cascade instead (issue 11)
  bool force = false;
};

// The cascade's cases on street frames of held-out seeds 1000 … (rendered here).
void run_cascade(const BenchDetectOptions& o) {
  const vision::LitterCascadeModel model = io::read_cascade_model(o.cascade_model);
  std::vector<cv::Mat> frames;
  for (int i = 0; i < o.frames; ++i) frames.push_back(eval::labelled_street_scene(1000 + i).bgr);
  const eval::BenchReport report = eval::bench_cascade(model, frames, o.runs);
  if (o.json)
    std::printf("%s\n", report.to_json().dump(2).c_str());
  else
    std::printf("%s", report.to_text().c_str());
}

void run(const BenchDetectOptions& o) {
  if (!o.cascade_model.empty()) return run_cascade(o);
  const std::vector<cv::Mat> templates = o.templates_dir.empty()
                                             ? synthetic::synthetic_template_set(12, 36)
                                             : io::templates_from_folder(o.templates_dir);
  std::vector<cv::Mat> frames;
  if (o.photos_dir.empty()) {
    frames = eval::synthetic_bench_frames(templates, o.frames);
  } else {
    for (const auto& f : io::list_image_files(o.photos_dir)) {
      cv::Mat resized;
      cv::resize(io::read_gray_image(f), resized, eval::kBenchFrame, 0, 0, cv::INTER_LINEAR);
      frames.push_back(resized);
      if (static_cast<int>(frames.size()) == o.frames) break;
    }
  }
  const auto frame_path = [&](std::size_t i) {
    return o.save_frames + "/frame" + std::to_string(i) + ".png";
  };
  if (!o.save_frames.empty()) {
    for (std::size_t i = 0; i < frames.size(); ++i)
      io::check_output_file(frame_path(i), o.force, "--save-frames");
    for (std::size_t i = 0; i < frames.size(); ++i) io::write_image(frames[i], frame_path(i));
  }
  const eval::BenchReport report = eval::bench_detect(
      templates, frames,
      {.k = o.k, .threads = o.threads, .runs = o.runs, .synthetic_frames = o.photos_dir.empty()});
  if (o.json)
    std::printf("%s\n", report.to_json().dump(2).c_str());
  else
    std::printf("%s", report.to_text().c_str());
}

}  // namespace

void add_bench_detect_command(CLI::App& bench) {
  auto o = std::make_shared<BenchDetectOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "detect", "Eigenspace detector vs brute-force matchTemplate vs the FFT lower bound");
  cmd->add_option("--templates", o->templates_dir,
                  "template folder (default: the built-in 12 × 36 synthetic set)");
  cmd->add_option("--photos", o->photos_dir, "use these photos, resized to 640×480, as frames");
  cmd->add_option("--save-frames", o->save_frames, "write the frames as PNGs into this folder");
  cmd->add_option("--frames", o->frames, "frames to cycle through")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--k", o->k, "K")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--threads", o->threads, "detector threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "timed runs per case")
      ->check(CLI::Range(3, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_option("--cascade-model", o->cascade_model,
                  "time the litter cascade of this model (cascade_640x480, verifier_full_frame) "
                  "on simulated street frames instead");
  cmd->add_flag("--force", o->force, "replace frames already in --save-frames");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
