#include "osr/head/stereo_camera.hpp"

namespace osr::head {
namespace {

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || a.size() != b.size() || a.type() != b.type()) return false;
  return cv::norm(a, b, cv::NORM_INF) == 0;
}

}  // namespace

std::string StereoCameraOptions::validate() const {
  if (frozen_frames < 2 || frozen_frames > 10000) return "frozen_frames must be in 2 … 10000";
  if (max_reopens < 0 || max_reopens > 1000) return "max_reopens must be in 0 … 1000";
  return {};
}

StereoCamera::StereoCamera(std::unique_ptr<Camera> left, std::unique_ptr<Camera> right,
                           const StereoCameraOptions& options)
    : left_(std::move(left)), right_(std::move(right)), options_(options) {
  require_valid(options_, "StereoCamera");
  OSR_CHECK(left_ && right_, "StereoCamera needs two cameras");
  for (Camera* c : {left_.get(), right_.get()}) {
    std::string why;
    if (!c->open(&why)) throw HardwareFault(FaultSource::kCamera, why);
  }
}

std::string StereoCamera::try_grab(StereoGrab& out) {
  Camera* cams[2] = {left_.get(), right_.get()};
  bool latched[2];
  for (int k = 0; k < 2; ++k) latched[k] = cams[k]->grab();
  out.time = std::chrono::steady_clock::now();
  for (int k = 0; k < 2; ++k)
    if (!latched[k]) {
      if (cams[k]->is_recording() && grabs_since_open_ > 0)
        throw EndOfInput(cams[k]->name() + ": end of the recording");
      return cams[k]->name() + ": no frame (dropped)";
    }
  cv::Mat* images[2] = {&out.left, &out.right};
  for (int k = 0; k < 2; ++k)
    if (!cams[k]->retrieve(*images[k])) return cams[k]->name() + ": frame does not decode";
  ++grabs_since_open_;
  std::string frozen;
  for (int k = 0; k < 2; ++k) {
    same_[k] = same_bytes(*images[k], previous_[k]) ? same_[k] + 1 : 0;
    previous_[k] = images[k]->clone();
    if (same_[k] + 1 >= options_.frozen_frames)
      frozen = cams[k]->name() + ": frozen (" + std::to_string(same_[k] + 1) + " identical frames)";
  }
  return frozen;
}

void StereoCamera::reopen(const std::string& why) {
  for (Camera* c : {left_.get(), right_.get()}) {
    std::string error;
    if (!c->open(&error)) throw HardwareFault(FaultSource::kCamera, why + "; re-open: " + error);
  }
  for (int k = 0; k < 2; ++k) {
    previous_[k].release();
    same_[k] = 0;
  }
  grabs_since_open_ = 0;
}

StereoGrab StereoCamera::grab() {
  while (true) {
    StereoGrab out;
    const std::string problem = try_grab(out);
    if (problem.empty()) {
      // A whole freeze window of changing frames since the re-open: the pair is back.
      if (grabs_since_open_ >= static_cast<std::size_t>(options_.frozen_frames)) reopens_ = 0;
      return out;
    }
    if (reopens_ >= options_.max_reopens)
      throw HardwareFault(FaultSource::kCamera,
                          problem + " after " + std::to_string(reopens_) + " re-opens");
    ++reopens_;
    if (on_fault_) on_fault_({FaultSource::kCamera, problem + "; pair re-opened", true});
    reopen(problem);
  }
}

}  // namespace osr::head
