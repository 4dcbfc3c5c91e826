// osr project: one point through every frame of the head, and its pixel in each image.

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "head_options.hpp"
#include "json_util.hpp"

namespace osr::tools {
namespace {

struct ProjectOptions {
  HeadOptions head;
  std::string frame = "lrf";
  std::vector<double> point;
  bool json = false;
};

std::string describe(const geometry::Projection& p) {
  if (!p.ok()) {
    return p.status == geometry::ProjectionStatus::kBehindCamera
               ? "none: behind the camera"
               : "none: outside the image (would be at " + std::to_string(p.pixel.x()) + ", " +
                     std::to_string(p.pixel.y()) + ")";
  }
  char text[64];
  std::snprintf(text, sizeof text, "(%.3f, %.3f)", p.pixel.x(), p.pixel.y());
  return text;
}

void run(const ProjectOptions& o) {
  const geometry::HeadGeometry head = o.head.load_head();
  const geometry::MotorAngles angles = o.head.angles(head);
  const Eigen::Vector3d p(o.point[0], o.point[1], o.point[2]);
  const geometry::HeadPoint hp = o.frame == "lrf" ? geometry::locate_lrf_point(head, angles, p)
                                                  : geometry::locate_robot_point(head, angles, p);
  if (o.json) {
    nlohmann::json out = {
        {"robot", to_json(hp.robot)},
        {"lrf", to_json(hp.lrf)},
        {"left_camera", to_json(hp.left_camera)},
        {"right_camera", to_json(hp.right_camera)},
        {"left_pixel", pixel_json(hp.left)},
        {"right_pixel", pixel_json(hp.right)},
        {"left_status", geometry::to_string(hp.left.status)},
        {"right_status", geometry::to_string(hp.right.status)},
        {"angles_rad", {angles.alpha, angles.beta, angles.gamma}},
    };
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  auto row = [](const char* name, const char* symbol, const Eigen::Vector3d& v) {
    std::printf("%-13s %-4s [%9.4f, %9.4f, %9.4f] m\n", name, symbol, v.x(), v.y(), v.z());
  };
  std::printf("head: %s, angles pan %.3f°, tilt %.3f°, roll %.3f°\n", o.head.config_name().c_str(),
              angles.alpha * 180 / M_PI, angles.beta * 180 / M_PI, angles.gamma * 180 / M_PI);
  row("robot", "Σr", hp.robot);
  row("lrf", "Σl", hp.lrf);
  row("left_camera", "Σcl", hp.left_camera);
  row("right_camera", "Σcr", hp.right_camera);
  std::printf("%-18s %s\n", "left_pixel (u,v)", describe(hp.left).c_str());
  std::printf("%-18s %s\n", "right_pixel (u,v)", describe(hp.right).c_str());
}

}  // namespace

void add_project_command(CLI::App& app) {
  auto o = std::make_shared<ProjectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "project", "Map a point through Σr, Σl, Σcl, Σcr into both images (Eq. 4, 8–10)");
  o->head.add_to(*cmd);
  cmd->add_option("--frame", o->frame, "frame of --point")
      ->check(CLI::IsMember({"lrf", "robot"}))
      ->capture_default_str();
  cmd->add_option("--point", o->point, "the point X,Y,Z in metres")
      ->required()
      ->delimiter(',')
      ->expected(3);
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run(*o); });
}

}  // namespace osr::tools
