#include "osr/urg_emulator/emulated_head.hpp"

#include <stdlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "osr/core/error.hpp"
#include "osr/sim/simulated_head.hpp"
#include "osr/urg_emulator/simulated_scene_source.hpp"

namespace osr::urg_emulator {
namespace {

namespace fs = std::filesystem;

// The board's soft limits: the kinematics' angle limits in pulses.
std::array<AxisLimits, 3> pulse_limits(const geometry::HeadKinematics& k) {
  const geometry::MotorAxis* axes[3] = {&k.pan, &k.tilt, &k.roll};
  std::array<AxisLimits, 3> out;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t a = axes[i]->pulses_from_angle(axes[i]->min_angle);
    const std::int64_t b = axes[i]->pulses_from_angle(axes[i]->max_angle);
    out[static_cast<std::size_t>(i)] = {std::min(a, b), std::max(a, b)};
  }
  return out;
}

std::string make_temp_folder() {
  std::string pattern = (fs::temp_directory_path() / "osr-emulated-head-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw osr::Error("cannot make a temporary folder " + pattern);
  return pattern;
}

void write_png(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw osr::Error(path + ": cannot write");
}

}  // namespace

std::string EmulatedHeadOptions::validate() const {
  const auto& names = sim::scene_names();
  if (std::find(names.begin(), names.end(), scene) == names.end())
    return "scene '" + scene + "' is not a simulator scene";
  if (frames < 1 || frames > 100000) return "frames must be in 1 … 100000";
  if (image_width < 16 || image_width > 4096) return "image_width must be in 16 … 4096";
  if (!(urg_period_s >= 0.001 && urg_period_s <= 10)) return "urg_period_s must be in [1 ms, 10 s]";
  if (!(motor_pulses_per_s > 0)) return "motor_pulses_per_s must be > 0";
  if (camera_freeze_at < 0) return "camera_freeze_at must be >= 0";
  if (auto why = motor_faults.validate(); !why.empty()) return "motor faults: " + why;
  if (auto why = cameras.validate(); !why.empty()) return "cameras: " + why;
  if (auto why = head.validate(); !why.empty()) return "head: " + why;
  return {};
}

EmulatedHardware::EmulatedHardware(const geometry::HeadGeometry& geometry,
                                   const EmulatedHeadOptions& options)
    : options_(options), geometry_(geometry) {
  require_valid(options_, "EmulatedHardware");
  require_valid(geometry, "EmulatedHardware: geometry");
  geometry_.left_intrinsics =
      geometry::scaled_to_width(geometry.left_intrinsics, options_.image_width);
  geometry_.right_intrinsics =
      geometry::scaled_to_width(geometry.right_intrinsics, options_.image_width);

  // The two cameras: frames of the simulated street at the head's standard pose.
  folder_ = make_temp_folder();
  left_ = folder_ + "/left";
  right_ = folder_ + "/right";
  fs::create_directories(left_);
  fs::create_directories(right_);
  sim::SimulatedHeadOptions sim_options;
  sim_options.seed = options_.seed;
  sim::SimulatedHead sim_head(sim::make_named_scene(options_.scene, options_.seed), geometry_, {},
                              sim_options);
  cv::Mat frozen;
  for (int k = 0; k < options_.frames; ++k) {
    const head::StereoFrame f = sim_head.grab_stereo();
    char name[32];
    std::snprintf(name, sizeof name, "/%06d.png", k);
    write_png(left_ + name, f.left);
    if (options_.camera_freeze_at > 0 && k == options_.camera_freeze_at) frozen = f.right;
    write_png(right_ + name, frozen.empty() ? f.right : frozen);
  }

  // The URG-04LX and the stepper board, each on its pty, served by its own thread.
  ranges_ = std::make_unique<SimulatedSceneSource>(
      sim::make_named_scene(options_.scene, options_.seed), geometry_.kinematics,
      geometry::MotorAngles{}, sim::UrgErrorModel{}, options_.seed);
  PtyEmulatorOptions urg_options;
  urg_options.scan_period_s = options_.urg_period_s;
  urg_options.max_log = 0;
  urg_ = std::make_unique<PtyEmulator>(urg_options, *ranges_);
  urg_path_ = urg_->open();
  StepperBoardOptions board;
  board.pulses_per_s = options_.motor_pulses_per_s;
  board.limits = pulse_limits(geometry_.kinematics);
  board.faults = options_.motor_faults;
  board.seed = options_.seed;
  motors_ = std::make_unique<MotorEmulator>(board);
  motor_path_ = motors_->open();
  urg_thread_ = std::thread([this] { urg_->run(stop_); });
  motor_thread_ = std::thread([this] { motors_->run(stop_); });
}

EmulatedHardware::~EmulatedHardware() {
  stop_ = true;
  if (urg_thread_.joinable()) urg_thread_.join();
  if (motor_thread_.joinable()) motor_thread_.join();
  std::error_code ec;
  fs::remove_all(folder_, ec);
}

std::size_t EmulatedHardware::urg_frames_sent() const { return urg_->counters().frames; }

std::unique_ptr<head::HardwareHead> EmulatedHardware::make_head() const {
  head::SerialMotorOptions motor = options_.motor;
  motor.device = motor_path_;
  lrf::UrgDriverOptions urg = options_.urg;
  urg.device = urg_path_;
  auto cameras = std::make_unique<head::StereoCamera>(std::make_unique<head::VideoCamera>(left_),
                                                      std::make_unique<head::VideoCamera>(right_),
                                                      options_.cameras);
  return std::make_unique<head::HardwareHead>(geometry_, std::move(cameras),
                                              std::make_unique<head::SerialMotorController>(motor),
                                              std::make_unique<lrf::UrgDriver>(urg), options_.head);
}

}  // namespace osr::urg_emulator
