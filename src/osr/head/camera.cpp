#include "osr/head/camera.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace osr::head {
namespace {

namespace fs = std::filesystem;

// The V4L2 index of "/dev/videoN" or "N"; -1 for anything else.
int device_index(const std::string& source) {
  std::string digits = source;
  if (digits.rfind("/dev/video", 0) == 0) digits = digits.substr(10);
  if (digits.empty() || digits.size() > 3) return -1;
  for (const char c : digits)
    if (c < '0' || c > '9') return -1;
  return std::stoi(digits);
}

bool is_image_name(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".ppm" ||
         ext == ".tif" || ext == ".tiff";
}

}  // namespace

struct VideoCamera::Capture {
  cv::VideoCapture capture;
};

VideoCamera::VideoCamera(std::string source)
    : source_(std::move(source)), capture_(std::make_unique<Capture>()) {}

VideoCamera::~VideoCamera() = default;

bool VideoCamera::is_recording() const { return device_index(source_) < 0; }

bool VideoCamera::open(std::string* why) {
  capture_->capture.release();
  images_.clear();
  next_image_ = 0;
  std::error_code ec;
  if (fs::is_directory(source_, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(source_, ec))
      if (e.is_regular_file() && is_image_name(e.path())) images_.push_back(e.path().string());
    std::sort(images_.begin(), images_.end());
    if (images_.empty()) *why = source_ + ": no image files in the folder";
    return !images_.empty();
  }
  const int index = device_index(source_);
  const bool ok =
      index >= 0 ? capture_->capture.open(index, cv::CAP_V4L2) : capture_->capture.open(source_);
  if (!ok || !capture_->capture.isOpened()) *why = source_ + ": OpenCV cannot open it";
  return ok && capture_->capture.isOpened();
}

bool VideoCamera::grab() {
  if (!images_.empty()) {
    if (next_image_ >= images_.size()) return false;
    ++next_image_;
    return true;
  }
  return capture_->capture.isOpened() && capture_->capture.grab();
}

bool VideoCamera::retrieve(cv::Mat& bgr) {
  cv::Mat frame;
  if (!images_.empty()) {
    if (next_image_ == 0) return false;
    frame = cv::imread(images_[next_image_ - 1], cv::IMREAD_COLOR);
  } else if (!capture_->capture.retrieve(frame)) {
    return false;
  }
  if (frame.empty()) return false;
  if (frame.type() == CV_8UC1) cv::cvtColor(frame, frame, cv::COLOR_GRAY2BGR);
  if (frame.type() != CV_8UC3) return false;
  bgr = frame;
  return true;
}

}  // namespace osr::head
