// osr detect: eigenspace bottle detection (ALGORITHMS.md §3.3) in one image, and the target
// choice (§4.1).

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "cascade_commands.hpp"
#include "commands.hpp"
#include "osr/draw/detections_view.hpp"
#include "osr/eval/peak_memory.hpp"
#include "osr/io/cascade_model_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::tools {
namespace {

struct DetectOptions {
  std::string model;
  std::string image;
  std::string out;
  std::string scan;  // cascade: a tilt scan to fuse with
  vision::DetectorOptions detector;
  bool single_scale = false;
  bool json = false;
  bool force = false;
};

void run(DetectOptions o) {
  if (!o.out.empty()) io::check_output_file(o.out, o.force, "--out");
  if (o.single_scale) o.detector.scales = {1.0};
  if (const std::string bad = o.detector.validate(); !bad.empty())
    throw CLI::ValidationError("detector options", bad);
  const vision::EigenModel model = io::read_eigen_model(o.model);
  const cv::Mat gray = io::read_gray_image(o.image);
  if (gray.cols < model.width || gray.rows < model.height)
    throw io::InputError(o.image, "",
                         "image is smaller than the model's " + std::to_string(model.width) + "×" +
                             std::to_string(model.height) + " template");
  // A detector keeps K+2 spectra per pyramid level: refuse frames that would need more than this.
  constexpr double kMaxDetectorGiB = 4.0;
  const double gib = vision::detector_memory_bytes(model, gray.size(), o.detector) / 1073741824.0;
  if (gib > kMaxDetectorGiB)
    throw io::InputError(o.image, "",
                         "image too large: the detector would need " + std::to_string(gib) +
                             " GiB (limit 4); resize it or search fewer/smaller --scales");
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  vision::SubspaceDetector detector(model, gray.size(), o.detector);
  const auto t1 = Clock::now();
  const auto dets = detector.detect(gray);
  const auto t2 = Clock::now();
  const auto target = vision::select_target(dets, gray.size());
  const double setup_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  if (!o.out.empty()) io::write_image(draw::draw_detections(gray, dets, target), o.out);
  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& d : dets)
      list.push_back({{"box", {d.box.x, d.box.y, d.box.width, d.box.height}},
                      {"window", {d.window.x, d.window.y, d.window.width, d.window.height}},
                      {"template", d.template_index},
                      {"ncc", d.ncc},
                      {"score", d.score},
                      {"scale", d.scale},
                      {"transposed", d.transposed}});
    nlohmann::json j = {{"detections", list},
                        {"target", target ? nlohmann::json(*target) : nlohmann::json(nullptr)},
                        {"ms", ms},
                        {"setup_ms", setup_ms},
                        {"levels", detector.levels()},
                        {"image", {gray.cols, gray.rows}},
                        {"peak_memory_mib", eval::peak_memory_mib()}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("%s: %zu detection(s) with R ≥ %.2f over %d level(s), %.1f ms (+ %.1f ms setup)\n",
              o.image.c_str(), dets.size(), o.detector.threshold, detector.levels(), ms, setup_ms);
  for (size_t i = 0; i < dets.size(); ++i) {
    const auto& d = dets[i];
    std::printf("  %s[%zu] box (%.0f, %.0f, %.0f×%.0f)  R %.3f  scale %.3f%s\n",
                target && *target == i ? "*" : " ", i, d.box.x, d.box.y, d.box.width, d.box.height,
                d.score, d.scale, d.transposed ? "  transposed" : "");
  }
  std::printf("target: %s\n", target ? std::to_string(*target).c_str() : "none");
  std::printf("peak memory: %.1f MiB\n", eval::peak_memory_mib());
  if (!o.out.empty()) std::printf("annotated: %s\n", o.out.c_str());
}

}  // namespace

void add_detect_command(CLI::App& app) {
  auto o = std::make_shared<DetectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Find bottles in an image: eigenspace NCC by FFT (Eq. 18), pyramid, target choice");
  cmd->add_option("--model", o->model, "model file from osr train")->required();
  cmd->add_option("--image", o->image, "image to search (PNG/JPEG/…, read as luminance)")
      ->required();
  cmd->add_option("--threshold", o->detector.threshold, "R_th")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  auto* scales = cmd->add_option("--scales", o->detector.scales, "pyramid scales, comma-separated")
                     ->delimiter(',')
                     ->check(CLI::Range(0.01, 4.0));
  cmd->add_flag("--single-scale", o->single_scale, "search at scale 1 only")->excludes(scales);
  cmd->add_flag("--transposed", o->detector.transposed_too,
                "also search the transposed image (bottles along the other axis)");
  cmd->add_option("--threads", o->detector.threads, "worker threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--min-ncc", o->detector.min_ncc,
                  "second test: approximate NCC with the best template ≥ this (0: off)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "annotated PNG to write (target in red)");
  cmd->add_option("--scan", o->scan,
                  "cascade: tilt scan (PCD in Σr, as osr sim scene writes it, at the standard head "
                  "angles) whose objects confirm, refute and add detections");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_flag("--force", o->force, "replace --out when it exists");
  cmd->callback([o] {
    if (io::model_file_method(o->model) == "cascade") {  // the model file says which method
      run_detect_cascade({o->model, o->image, o->out, o->scan, o->json, o->force});
      return;
    }
    if (!o->scan.empty())
      throw CLI::ValidationError("--scan",
                                 "fusion needs a cascade model (osr train --method cascade)");
    run(*o);
  });
}

}  // namespace osr::tools
