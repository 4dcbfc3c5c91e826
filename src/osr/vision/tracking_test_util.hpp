#pragma once
// Synthetic colour frames for the tracking tests: a grey, slightly noisy background (no hue)
// with saturated blobs and grey occluders at known places.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace osr::vision::testing {

inline const cv::Scalar kOrange(0, 120, 255);  // BGR, saturated: a label or cap
inline const cv::Scalar kGreen(60, 200, 40);

struct Blob {
  cv::Rect2d box;  // where it is (may reach outside the frame)
  cv::Scalar bgr;  // its colour
};

// A 320×240 frame: grey noise (seeded), the blobs as filled ellipses inscribed in their boxes,
// then the occluders as flat grey rectangles on top.
inline cv::Mat blob_frame(const std::vector<Blob>& blobs, const std::vector<cv::Rect>& occluders,
                          int seed, cv::Size size = {320, 240}) {
  cv::Mat frame(size, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed) + 1);
  cv::Mat noise(size, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 100, 140);
  cv::cvtColor(noise, frame, cv::COLOR_GRAY2BGR);
  for (const Blob& b : blobs) {
    const cv::Point2f c(static_cast<float>(b.box.x + b.box.width / 2),
                        static_cast<float>(b.box.y + b.box.height / 2));
    cv::ellipse(frame, cv::RotatedRect(c, cv::Size2f(b.box.size()), 0), b.bgr, cv::FILLED);
  }
  for (const cv::Rect& r : occluders) cv::rectangle(frame, r, cv::Scalar(90, 90, 90), cv::FILLED);
  return frame;
}

inline cv::Point2d centre_of(const cv::Rect2d& r) {
  return {r.x + r.width / 2, r.y + r.height / 2};
}

}  // namespace osr::vision::testing
