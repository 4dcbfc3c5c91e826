// osr scan: planes, objects and bottle postures of one point cloud (chapter §3.2), organised
// or not (issue 15).

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "osr/cloud/scan_measurement.hpp"
#include "osr/draw/scan_views.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/output_path.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/ply.hpp"
#include "osr/io/point_cloud_file.hpp"
#include "osr/io/scan_raw.hpp"
#include "osr/lrf/tilt_assembly.hpp"
#include "scan_json.hpp"
#ifdef OSR_HAVE_ROS
#include "osr/ros/bag_reader.hpp"
#endif

namespace osr::tools {
namespace {

struct ScanCommandOptions {
  std::string input;
  std::string method = "psf";
  std::string ply;
  std::string png;
  std::string config;
  std::vector<double> viewpoint{0.0, 0.0, 0.4};
  std::vector<double> floor_normal{0.0, 0.0, 1.0};
  bool viewpoint_given = false, floor_normal_given = false;  // on the command line
  std::uint64_t seed = 1;
  bool json = false;
  bool force = false;
};

// A PCD or PLY file, a raw tilt scan (scan_raw.txt: URG ranges + head angles) assembled into Σr
// with the head's kinematics (--config, else the embedded default head), or the last cloud of a
// bag `osr record` wrote.
io::CloudFile load_cloud(const std::string& path, const std::string& config) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".pcd" || ext == ".ply") return io::read_cloud_file(path);
  if (ext == ".txt") {
    const geometry::HeadGeometry head =
        config.empty() ? io::default_head_geometry() : io::load_head_config(config);
    io::CloudFile c;
    c.grid = lrf::assemble_tilt_scan(io::read_scan_raw(path), head.kinematics, UrgParameters{});
    return c;
  }
#ifdef OSR_HAVE_ROS
  if (ext == ".bag") {  // the last sweep recorded
    io::CloudFile c;
    c.grid = ros::read_bag_clouds(path).back().grid;
    return c;
  }
#endif
  throw io::InputError(path, "",
                       "expected a .pcd or .ply file, a scan_raw .txt file or a ROS .bag");
}

// A vector from the command line when given there, else from the file when it says, else the
// default (Σr's); `source` says which.
Eigen::Vector3d choose(const std::vector<double>& option, bool given,
                       const std::optional<Eigen::Vector3d>& from_file, std::string& source) {
  source = given ? "option" : from_file ? "file" : "default";
  if (!given && from_file) return *from_file;
  return {option[0], option[1], option[2]};
}

// Fewer valid (finite) points than this is no scan of a scene: an all-NaN, all-inf or nearly
// empty cloud is an error, not an empty street.
constexpr std::size_t kMinValidPoints = 100;

void check_valid_points(const PointGrid& grid, const std::string& path) {
  const std::size_t valid = grid.count_valid();
  if (valid < kMinValidPoints)
    throw io::InputError(path, "",
                         "only " + std::to_string(valid) + " of " + std::to_string(grid.size()) +
                             " points are valid (finite x, y, z); a scan needs at least " +
                             std::to_string(kMinValidPoints));
}

void run(const ScanCommandOptions& o) {
  if (!o.ply.empty()) io::check_output_file(o.ply, o.force, "--ply");
  if (!o.png.empty()) io::check_output_file(o.png, o.force, "--png");
  const io::CloudFile cloud_file = load_cloud(o.input, o.config);
  const PointGrid& grid = cloud_file.grid;
  check_valid_points(grid, o.input);
  cloud::ScanMeasurementOptions options;
  options.method = o.method == "rht" ? cloud::PlaneMethod::kRht : cloud::PlaneMethod::kPsf;
  std::string viewpoint_source, floor_source;
  const Eigen::Vector3d viewpoint =
      choose(o.viewpoint, o.viewpoint_given, cloud_file.viewpoint, viewpoint_source);
  const Eigen::Vector3d floor =
      choose(o.floor_normal, o.floor_normal_given, cloud_file.floor_normal, floor_source);
  if (!(floor.norm() > 0)) throw CLI::ValidationError("--floor-normal", "must be non-zero");
  options.psf.viewpoint = options.rht.viewpoint = viewpoint;
  options.psf.expected_floor_normal = options.rht.expected_floor_normal = floor;
  options.seed = o.seed;
  const auto t0 = std::chrono::steady_clock::now();
  const cloud::ScanMeasurement m = cloud::measure_scan(
      grid, cloud_file.normals.empty() ? nullptr : &cloud_file.normals, options);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const cv::Mat views = o.png.empty() ? cv::Mat() : draw::draw_scan_views(grid, m);
  if (!o.ply.empty()) io::write_ply(o.ply, grid, m.labels);
  if (!o.png.empty()) io::write_image(views, o.png);
  if (o.json) {
    nlohmann::json j = scan_json(m, ms);
    j["valid_points"] = grid.count_valid();
    j["grid"] = {grid.width, grid.height};
    j["normals"] = cloud::to_string(m.normals);
    j["points_with_normals"] = m.points_with_normals;
    j["file_has_normals"] = !cloud_file.normals.empty();
    j["viewpoint"] = {{"value", {viewpoint.x(), viewpoint.y(), viewpoint.z()}},
                      {"source", viewpoint_source}};
    j["floor_normal"] = {{"value", {floor.x(), floor.y(), floor.z()}}, {"source", floor_source}};
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::printf("%s: %d×%d grid, %zu valid points, method %s, normals %s, %.1f ms\n", o.input.c_str(),
              grid.width, grid.height, grid.count_valid(), o.method.c_str(),
              cloud::to_string(m.normals), ms);
  for (std::size_t p = 0; p < m.planes.planes.size(); ++p) {
    const auto& pl = m.planes.planes[p];
    std::printf("plane %zu%s: normal (%.4f, %.4f, %.4f) offset %.4f m, %zu inliers, rms %.1f mm\n",
                p, static_cast<int>(p) == m.floor ? " (floor)" : "", pl.normal.x(), pl.normal.y(),
                pl.normal.z(), pl.offset, pl.inliers.size(), pl.rms * 1000);
  }
  for (std::size_t k = 0; k < m.objects.size(); ++k) {
    const auto& b = m.objects[k].posture;
    char yaw[32] = "-";
    if (!b.standing) std::snprintf(yaw, sizeof yaw, "%.1f°", b.yaw * 180 / M_PI);
    std::printf(
        "object %zu: %s, centre (%.3f, %.3f, %.3f) m, axis (%.3f, %.3f, %.3f), length %.0f "
        "mm, radius %.0f mm, yaw %s, %zu points\n",
        k, b.standing ? "standing" : "lying", b.center.x(), b.center.y(), b.center.z(), b.axis.x(),
        b.axis.y(), b.axis.z(), b.length * 1000, b.radius * 1000, yaw, b.points);
  }
  if (m.planes.planes.empty()) std::printf("no plane found\n");
  if (m.objects.empty()) std::printf("no object found\n");
}

}  // namespace

void add_scan_command(CLI::App& app) {
  auto o = std::make_shared<ScanCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "scan", "Planes (PSF or RHT), objects and bottle postures of a point cloud");
  cmd->add_option("--input", o->input,
                  "cloud: FILE.pcd (ascii, binary, binary_compressed; organised or not), "
                  "FILE.ply (ascii, binary little-endian), a scan_raw FILE.txt or a ROS .bag from "
                  "osr record (its last /osr/cloud)")
      ->required();
  cmd->add_option("--method", o->method, "plane finder")
      ->check(CLI::IsMember({"psf", "rht"}))
      ->capture_default_str();
  cmd->add_option("--config", o->config,
                  "head configuration YAML a scan_raw .txt is assembled with (default: the "
                  "embedded head)");
  cmd->add_option("--ply", o->ply, "write the points coloured by label to this PLY file");
  cmd->add_option("--png", o->png, "write a top and side view coloured by label to this PNG");
  auto* viewpoint = cmd->add_option("--viewpoint", o->viewpoint,
                                    "sensor position X,Y,Z in the cloud's frame, m (default: "
                                    "the file's VIEWPOINT or 'comment viewpoint', else Σr's)")
                        ->delimiter(',')
                        ->expected(3)
                        ->capture_default_str();
  auto* floor_normal =
      cmd->add_option("--floor-normal", o->floor_normal,
                      "expected floor normal X,Y,Z in the cloud's frame (default: the file's "
                      "floor_normal comment, else Σr's)")
          ->delimiter(',')
          ->expected(3)
          ->capture_default_str();
  cmd->add_option("--seed", o->seed, "RHT's random seed")->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON (with valid_points, the finite points read)");
  cmd->add_flag("--force", o->force, "replace --ply and --png when they exist");
  cmd->callback([o, viewpoint, floor_normal] {
    o->viewpoint_given = viewpoint->count() > 0;
    o->floor_normal_given = floor_normal->count() > 0;
    run(*o);
  });
}

}  // namespace osr::tools
