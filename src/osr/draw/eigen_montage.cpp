#include "osr/draw/eigen_montage.hpp"

#include <algorithm>

namespace osr::draw {

namespace {
cv::Mat stretch_to_u8(const cv::Mat& m) {
  double lo, hi;
  cv::minMaxLoc(m, &lo, &hi);
  cv::Mat out;
  m.convertTo(out, CV_8U, hi > lo ? 255.0 / (hi - lo) : 0.0,
              hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
  return out;
}
}  // namespace

cv::Mat eigen_montage(const vision::EigenModel& model, const std::vector<cv::Mat>& templates,
                      int columns) {
  const int w = model.width, h = model.height, gap = 4;
  const int shown = std::min<int>(columns, static_cast<int>(templates.size()));
  const int rows = 1 + (shown > 0 ? 2 : 0);
  cv::Mat out(rows * (h + gap) + gap, columns * (w + gap) + gap, CV_8UC1, cv::Scalar(128));
  auto place = [&](const cv::Mat& tile, int row, int col) {
    tile.copyTo(out(cv::Rect(gap + col * (w + gap), gap + row * (h + gap), w, h)));
  };
  for (int i = 0; i <= model.k && i < columns; ++i) {
    cv::Mat ui(h, w, CV_32F, const_cast<float*>(model.eigen_image(i)));
    place(stretch_to_u8(ui), 0, i);
  }
  for (int j = 0; j < shown; ++j) {
    // Spread the shown templates over the whole set.
    const std::size_t idx =
        (static_cast<std::size_t>(j) * templates.size() / shown + 5 * j) % templates.size();
    const cv::Mat t = vision::normalise_template(templates[idx], w, h);
    if (t.empty()) continue;
    place(stretch_to_u8(t), 1, j);
    place(stretch_to_u8(vision::reconstruct(model, t)), 2, j);
  }
  return out;
}

}  // namespace osr::draw
