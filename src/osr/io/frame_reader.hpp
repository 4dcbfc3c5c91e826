#pragma once
// The frames `osr track` and `osr eval track --otb` read: a video file (anything OpenCV's
// videoio opens) or a folder of images — OTB's layout (DIR/img/0001.jpg … beside
// DIR/groundtruth_rect.txt) or images straight in DIR — in name order, in colour.

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace osr::io {

class FrameReader {
 public:
  // Opens the video or folder and reads its first frame. Throws InputError when it is missing,
  // cannot be read or holds no frame.
  explicit FrameReader(const std::string& path);
  ~FrameReader();
  FrameReader(FrameReader&&) noexcept;
  FrameReader& operator=(FrameReader&&) noexcept;

  // The next frame (CV_8UC3 BGR), false at the end. Throws InputError on an image file that
  // does not decode or a frame of another size than the first.
  bool next(cv::Mat& bgr);
  cv::Size frame_size() const;
  const std::string& path() const;
  bool is_folder() const;
  // Frames per second a video declares (0 for a folder or when unknown).
  double fps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// OTB's groundtruth_rect.txt: one box x,y,w,h per line (top-left corner, pixels), the numbers
// separated by commas, tabs or spaces, lines ending in LF or CRLF; blank lines are skipped.
// Throws InputError naming the line when one is not four numbers with w, h > 0.
std::vector<cv::Rect2d> read_otb_groundtruth(const std::string& path);

// DIR/groundtruth_rect.txt when DIR is a folder holding one, else nullopt.
std::optional<std::string> otb_groundtruth_path(const std::string& dir);

}  // namespace osr::io
