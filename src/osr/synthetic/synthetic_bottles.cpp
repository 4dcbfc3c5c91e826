#include "osr/synthetic/synthetic_bottles.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"

namespace osr::synthetic {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kSupersample = 3;  // render at 3× and average down, for smooth edges
}  // namespace

std::vector<BottleKind> default_bottle_kinds() {
  std::vector<BottleKind> kinds;
  for (int i = 0; i < 12; ++i) {
    BottleKind k;
    k.length = 0.70 + 0.025 * (i % 7);
    k.diameter = 0.26 + 0.03 * (i % 5);
    k.neck = 0.18 + 0.02 * (i % 4);
    k.body_albedo = 0.55 + 0.04 * (i % 8);
    k.label_albedo = (i % 3 == 0) ? 0.30 : (i % 3 == 1 ? 0.85 : 0.55);
    k.cap_albedo = (i % 2) ? 0.95 : 0.40;
    kinds.push_back(k);
  }
  return kinds;
}

cv::Mat render_bottle_template(const BottleKind& kind, double rotation, double depression,
                               cv::Size size) {
  const int ss = kSupersample;
  cv::Mat big(size.height * ss, size.width * ss, CV_32F, cv::Scalar(0));
  const double len = kind.length * size.width * ss;  // full length in (supersampled) pixels
  const double radius = 0.5 * kind.diameter * len;
  const double body_end = (1.0 - kind.neck) * len;  // along the axis from the base
  const double neck_radius = 0.38 * radius;
  const double cap_start = len - 0.06 * len;
  // Projected axis: rotation about the vertical, the component towards the camera shortened
  // by sin(depression).
  const double ax = std::cos(rotation), ay = std::sin(rotation) * std::sin(depression);
  const double axis_len = std::hypot(ax, ay);
  const double ux = ax / axis_len, uy = ay / axis_len;  // unit image direction of the axis
  const double cx = big.cols / 2.0, cy = big.rows / 2.0;
  // Light from the upper left, a little towards the camera.
  const double lx = -0.5, lz = 0.85;
  for (int r = 0; r < big.rows; ++r) {
    float* row = big.ptr<float>(r);
    for (int c = 0; c < big.cols; ++c) {
      const double dx = c + 0.5 - cx, dy = r + 0.5 - cy;
      const double along = (dx * ux + dy * uy) / axis_len + len / 2;  // 0 … len from the base
      const double across = -dx * uy + dy * ux;  // perpendicular, not foreshortened
      if (along < 0 || along > len) continue;
      double rad;
      if (along < body_end)
        rad = radius;
      else if (along < body_end + 0.35 * (len - body_end))  // shoulder: taper to the neck
        rad = radius + (neck_radius - radius) * (along - body_end) / (0.35 * (len - body_end));
      else
        rad = neck_radius;
      // Rounded base.
      if (along < 0.08 * len) rad *= std::sqrt(std::max(0.0, along / (0.08 * len)));
      if (std::abs(across) > rad) continue;
      const double nv = across / rad;  // −1 … 1 across the cylinder
      const double nz = std::sqrt(std::max(0.0, 1 - nv * nv));
      const double diffuse = std::max(0.0, lx * nv + lz * nz);
      const double specular = std::pow(std::max(0.0, nz * 0.9 + nv * -0.3), 24.0);
      double albedo = kind.body_albedo;
      if (along > 0.30 * len && along < 0.58 * len) albedo = kind.label_albedo;
      if (along >= cap_start) albedo = kind.cap_albedo;
      const double v =
          255.0 * std::clamp(albedo * (0.25 + 0.75 * diffuse) + 0.35 * specular, 0.0, 1.0);
      row[c] = static_cast<float>(std::max(v, 8.0));  // the bottle never reads as background 0
    }
  }
  cv::Mat small;
  cv::resize(big, small, size, 0, 0, cv::INTER_AREA);
  cv::Mat out;
  small.convertTo(out, CV_8U);
  return out;
}

std::vector<cv::Mat> synthetic_template_set(int kinds, int rotations, cv::Size size) {
  const std::vector<BottleKind> all = default_bottle_kinds();
  std::vector<cv::Mat> out;
  for (int k = 0; k < kinds; ++k) {
    const double depression = (10.0 + 10.0 * (k % 4)) * kPi / 180.0;
    for (int j = 0; j < rotations; ++j)
      out.push_back(
          render_bottle_template(all[k % all.size()], 2 * kPi * j / rotations, depression, size));
  }
  return out;
}

cv::Mat synthetic_ground(cv::Size size, std::mt19937_64& rng) {
  std::normal_distribution<float> noise(0.0f, 1.0f);
  auto noise_image = [&](cv::Size s) {
    cv::Mat m(s, CV_32F);
    for (int r = 0; r < m.rows; ++r)
      for (int c = 0; c < m.cols; ++c) m.at<float>(r, c) = noise(rng);
    return m;
  };
  cv::Mat fine = noise_image(size);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), 1.2);
  cv::Mat coarse_small =
      noise_image(cv::Size(std::max(2, size.width / 24), std::max(2, size.height / 24)));
  cv::Mat coarse;
  cv::resize(coarse_small, coarse, size, 0, 0, cv::INTER_CUBIC);
  cv::Mat ground(size, CV_32F);
  for (int r = 0; r < size.height; ++r)
    for (int c = 0; c < size.width; ++c)
      ground.at<float>(r, c) = 110.0f + 20.0f * r / size.height + 30.0f * fine.at<float>(r, c) +
                               18.0f * coarse.at<float>(r, c);
  cv::Mat out;
  ground.convertTo(out, CV_8U);
  return out;
}

cv::Rect paste_template(cv::Mat& frame, const cv::Mat& tpl, cv::Point top_left, double scale,
                        bool opaque) {
  OSR_CHECK(frame.type() == CV_8UC1 && tpl.type() == CV_8UC1 && scale > 0,
            "paste_template: 8-bit grayscale images and a scale > 0");
  cv::Mat scaled;
  const cv::Size s(static_cast<int>(std::lround(tpl.cols * scale)),
                   static_cast<int>(std::lround(tpl.rows * scale)));
  cv::resize(tpl, scaled, s, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const cv::Rect window(top_left, s);
  const cv::Rect clipped = window & cv::Rect(0, 0, frame.cols, frame.rows);
  if (clipped.empty()) return clipped;
  const cv::Mat src = scaled(cv::Rect(clipped.tl() - top_left, clipped.size()));
  cv::Mat dst = frame(clipped);
  if (opaque)
    src.copyTo(dst);
  else
    src.copyTo(dst, src > 0);
  return clipped;
}

}  // namespace osr::synthetic
