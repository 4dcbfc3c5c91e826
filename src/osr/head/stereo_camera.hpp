#pragma once
// The head's two cameras as one pair: both latched, then both decoded, with the host time of
// the latch; a camera that delivers nothing (dropped) or the same bytes again and again
// (frozen: a live sensor always has noise) is reported and the pair re-opened.

#include <chrono>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "osr/head/camera.hpp"
#include "osr/head/hardware_fault.hpp"

namespace osr::head {

struct StereoCameraOptions {
  int frozen_frames = 5;  // identical frames in a row that mean a frozen camera (≥ 2)
  int max_reopens =
      3;  // re-opens in a row, without frozen_frames good frames between, before giving up
  std::string validate() const;
};

struct StereoGrab {
  cv::Mat left, right;                         // CV_8UC3
  std::chrono::steady_clock::time_point time;  // when both were latched
};

class StereoCamera {
 public:
  // Opens both; throws HardwareFault when one cannot be opened.
  StereoCamera(std::unique_ptr<Camera> left, std::unique_ptr<Camera> right,
               const StereoCameraOptions& options = {});

  // The next pair. Dropped or frozen cameras are reported through the handler and the pair is
  // re-opened; HardwareFault after max_reopens in a row, EndOfInput when a recording ended.
  StereoGrab grab();
  void set_fault_handler(std::function<void(const FaultReport&)> handler) {
    on_fault_ = std::move(handler);
  }

 private:
  // Empty when both delivered a frame, else what went wrong (EndOfInput thrown at a
  // recording's end).
  std::string try_grab(StereoGrab& out);
  void reopen(const std::string& why);

  std::unique_ptr<Camera> left_, right_;
  StereoCameraOptions options_;
  std::function<void(const FaultReport&)> on_fault_;
  cv::Mat previous_[2];
  int same_[2] = {0, 0};  // frames in a row equal to the one before
  std::size_t grabs_since_open_ = 0;
  int reopens_ = 0;  // re-opens since the pair last delivered a whole freeze window
};

}  // namespace osr::head
