#pragma once
// One camera of the head: a V4L2 device (/dev/videoN), a video file or a folder of images,
// read with OpenCV. grab() and retrieve() are split as in cv::VideoCapture, so that a stereo
// pair latches both exposures first and decodes after (stereo_camera.hpp).

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::head {

class Camera {
 public:
  virtual ~Camera() = default;
  // Opens (or re-opens from the start) the source; false and `*why` when it cannot.
  virtual bool open(std::string* why) = 0;
  // Latches the next frame; false when none came (a device dropped, the end of a file).
  virtual bool grab() = 0;
  // Decodes the latched frame into `bgr` (CV_8UC3); false when it cannot.
  virtual bool retrieve(cv::Mat& bgr) = 0;
  // True for a recording (file, folder), whose end is the end of the input, not a fault.
  virtual bool is_recording() const = 0;
  virtual std::string name() const = 0;
};

// /dev/videoN (or a bare number) opens that V4L2 device; a folder its image files in name
// order; anything else goes to cv::VideoCapture (video files, image patterns like a/%04d.png).
class VideoCamera final : public Camera {
 public:
  explicit VideoCamera(std::string source);
  ~VideoCamera() override;
  bool open(std::string* why) override;
  bool grab() override;
  bool retrieve(cv::Mat& bgr) override;
  bool is_recording() const override;
  std::string name() const override { return source_; }

 private:
  struct Capture;  // the cv::VideoCapture, kept out of this header
  std::string source_;
  std::unique_ptr<Capture> capture_;
  std::vector<std::string> images_;  // a folder's files, in name order
  std::size_t next_image_ = 0;
};

}  // namespace osr::head
