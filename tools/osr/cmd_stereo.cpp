// osr stereo: the Birchfield–Tomasi disparity of a pair (rectified from the head's calibration
// unless --rectified), written as a 16-bit PNG (disparity × scale, 0 = unknown, Middlebury's
// convention) and optionally as a PLY cloud in Σcl, or in Σr when motor angles are given.

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "commands.hpp"
#include "head_options.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/ply.hpp"
#include "osr/stereo/bt_matcher.hpp"
#include "osr/stereo/depth.hpp"
#include "osr/stereo/rectification.hpp"

namespace osr::tools {
namespace {

struct StereoCmd {
  HeadOptions head;
  std::string left, right, out, ply;
  bool rectified = false;
  int max_disparity = 63;
  double scale = 16;
  bool json = false;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void run(const StereoCmd& o) {
  const cv::Mat left = io::read_gray_image(o.left), right = io::read_gray_image(o.right);
  if (left.size() != right.size())
    throw io::InputError(o.right, "",
                         "is " + std::to_string(right.cols) + "x" + std::to_string(right.rows) +
                             " but " + o.left + " is " + std::to_string(left.cols) + "x" +
                             std::to_string(left.rows));
  if (o.max_disparity >= left.cols)
    throw io::InputError("--max-disparity", "",
                         std::to_string(o.max_disparity) + " must be less than the image width " +
                             std::to_string(left.cols));
  if (o.max_disparity > 255)
    throw io::InputError("--max-disparity", "",
                         std::to_string(o.max_disparity) + " is more than the matcher's 255");
  const geometry::HeadGeometry head = o.head.load_head();
  const auto t0 = std::chrono::steady_clock::now();
  cv::Mat l = left, r = right;
  stereo::RectifiedGeometry geo;
  if (o.rectified) {
    geo = stereo::RectifiedGeometry::ideal(head.left_intrinsics, head.stereo_rig().baseline());
    geo.width = left.cols;
    geo.height = left.rows;
  } else {
    const auto& k = head.left_intrinsics;
    if (k.width != left.cols || k.height != left.rows)
      throw io::InputError(o.head.config_name(), "image_width/image_height",
                           "the calibration is " + std::to_string(k.width) + "x" +
                               std::to_string(k.height) + " but the images are " +
                               std::to_string(left.cols) + "x" + std::to_string(left.rows) +
                               " (pass --rectified for a pair that is already rectified)");
    const stereo::Rectifier rectifier(head.stereo_rig());
    const stereo::RectifiedPair pair = rectifier.rectify(left, right);
    l = pair.left;
    r = pair.right;
    geo = rectifier.geometry();
  }
  const double rectify_ms = ms_since(t0);
  stereo::MatcherOptions mo;
  mo.max_disparity = o.max_disparity;
  const auto t1 = std::chrono::steady_clock::now();
  const cv::Mat disparity = stereo::match_stereo(l, r, mo);
  const double match_ms = ms_since(t1);
  const double coverage = static_cast<double>(cv::countNonZero(disparity > 0)) / disparity.total();
  if (!o.out.empty()) {
    cv::Mat png;
    disparity.convertTo(png, CV_16U, o.scale);
    io::write_image(png, o.out);
  }
  std::size_t points = 0;
  const bool in_robot = !o.head.angles_deg.empty() || !o.head.pulses.empty();
  if (!o.ply.empty()) {
    PointGrid grid = stereo::disparity_to_points(disparity, geo);
    if (in_robot)
      grid = stereo::transform_points(grid, head.robot_from_left_camera(o.head.angles(head)));
    points = grid.count_valid();
    io::write_ply(o.ply, grid, {});
  }
  if (o.json) {
    nlohmann::json j = {{"left", o.left},
                        {"right", o.right},
                        {"size", {left.cols, left.rows}},
                        {"rectified_input", o.rectified},
                        {"max_disparity", o.max_disparity},
                        {"focal_px", geo.focal_px},
                        {"baseline_m", geo.baseline_m},
                        {"coverage", coverage},
                        {"time_ms", {{"rectify", rectify_ms}, {"match", match_ms}}},
                        {"out", o.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out)},
                        {"scale", o.scale},
                        {"ply", o.ply.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.ply)},
                        {"ply_frame", in_robot ? "robot" : "left_camera"},
                        {"points", points}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf(
        "%dx%d pair, disparities 0-%d: %.1f %% of pixels matched in %.1f ms (rectify %.1f ms)\n",
        left.cols, left.rows, o.max_disparity, 100 * coverage, match_ms, rectify_ms);
    if (!o.out.empty())
      std::printf("wrote %s (disparity x %g, 0 = unknown)\n", o.out.c_str(), o.scale);
    if (!o.ply.empty())
      std::printf("wrote %s (%zu points in %s)\n", o.ply.c_str(), points,
                  in_robot ? "the robot frame" : "the left camera frame");
  }
}

}  // namespace

void add_stereo_command(CLI::App& app) {
  auto o = std::make_shared<StereoCmd>();
  CLI::App* cmd = app.add_subcommand(
      "stereo", "Birchfield-Tomasi disparity of a stereo pair, as a 16-bit PNG and a cloud");
  cmd->add_option("--left", o->left, "left image (any format OpenCV reads)")->required();
  cmd->add_option("--right", o->right, "right image")->required();
  o->head.add_to(*cmd);
  auto* rect = cmd->add_flag("--rectified", o->rectified,
                             "the pair is already rectified (no calibration needed; the cloud "
                             "uses the head's left focal length and baseline)");
  if (auto* config = cmd->get_option_no_throw("--config")) rect->excludes(config);
  cmd->add_option("--max-disparity", o->max_disparity,
                  "largest disparity searched, px (at most 255, less than the image width)")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "disparity PNG (16-bit, disparity x scale, 0 = unknown)");
  cmd->add_option("--scale", o->scale, "disparity scale of the PNG")
      ->check(CLI::Range(1.0, 256.0))
      ->capture_default_str();
  cmd->add_option("--ply", o->ply, "point cloud (PLY; Σr with --angles/--pulses, else Σcl)");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
