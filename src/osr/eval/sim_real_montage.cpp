#include "osr/eval/sim_real_montage.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/eval/detect_cascade.hpp"
#include "osr/io/image_files.hpp"

namespace osr::eval {
namespace {

constexpr int kMontageGap = 4, kMontageLabel = 44;

// A square crop around `box` (its longer side plus 15 %), grey beyond the image, at side².
cv::Mat square_crop(const cv::Mat& bgr, const cv::Rect2d& box, int side) {
  const int s = static_cast<int>(std::max(box.width, box.height) * 1.15) + 2;
  const int x = static_cast<int>(box.x + box.width / 2) - s / 2;
  const int y = static_cast<int>(box.y + box.height / 2) - s / 2;
  cv::Mat padded;
  cv::copyMakeBorder(bgr, padded, s, s, s, s, cv::BORDER_CONSTANT, cv::Scalar(128, 128, 128));
  cv::Mat out;
  cv::resize(padded(cv::Rect(x + s, y + s, s, s)), out, cv::Size(side, side), 0, 0,
             s > side ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

}  // namespace

std::string MontageOptions::validate() const {
  if (per_row < 1 || per_row > 64) return "per_row must lie in 1 … 64";
  if (side < 16 || side > 512) return "side must lie in 16 … 512";
  if (max_scenes < 1) return "max_scenes must be >= 1";
  return {};
}

cv::Mat sim_vs_real_montage(const std::vector<io::VocAnnotation>& photos, const MontageOptions& o) {
  require_valid(o, "sim_vs_real_montage");
  std::vector<cv::Mat> sim, worn, real;
  const bool with_worn = !o.look.plain();
  for (int i = 0; i < o.max_scenes && static_cast<int>(sim.size()) < o.per_row; ++i) {
    const LabelledScene s = labelled_street_scene(o.first_seed + i, o.cache_dir);
    // The same object in the same scene with the look asked for: its litter is listed alike.
    const LabelledScene w =
        with_worn ? labelled_street_scene(o.first_seed + i, o.cache_dir, o.look) : LabelledScene{};
    if (with_worn && w.litter.size() != s.litter.size()) continue;
    for (std::size_t k = 0; k < s.litter.size(); ++k) {
      const LitterTruth& t = s.litter[k];
      if (t.inside && t.visible_pixels >= 0.5 * t.box.area() &&
          std::max(t.box.width, t.box.height) >= 32) {
        sim.push_back(square_crop(s.bgr, t.box, o.side));
        if (with_worn) worn.push_back(square_crop(w.bgr, w.litter[k].box, o.side));
        break;
      }
    }
  }
  const std::size_t n = photos.size();
  for (int i = 0; i < o.per_row && n > 0; ++i) {
    const io::VocAnnotation& a = photos[static_cast<std::size_t>(i) * n / o.per_row];
    if (a.objects.empty()) continue;
    const cv::Mat photo = io::read_colour_image(a.image_path);
    const double sx = static_cast<double>(photo.cols) / a.width;
    const double sy = static_cast<double>(photo.rows) / a.height;
    const cv::Rect& b = a.objects.front().box;
    real.push_back(
        square_crop(photo, cv::Rect2d(b.x * sx, b.y * sy, b.width * sx, b.height * sy), o.side));
  }
  const int cols = kMontageLabel + o.per_row * (o.side + kMontageGap) + kMontageGap;
  std::vector<std::pair<const char*, const std::vector<cv::Mat>*>> lines = {{"sim", &sim}};
  if (with_worn) lines.emplace_back("worn", &worn);
  lines.emplace_back("real", &real);
  const int rows = static_cast<int>(lines.size()) * (o.side + kMontageGap) + kMontageGap;
  cv::Mat sheet(rows, cols, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t r = 0; r < lines.size(); ++r) {
    const int y = kMontageGap + static_cast<int>(r) * (o.side + kMontageGap);
    cv::putText(sheet, lines[r].first, cv::Point(4, y + o.side / 2 + 5), cv::FONT_HERSHEY_SIMPLEX,
                0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (std::size_t c = 0; c < lines[r].second->size(); ++c)
      (*lines[r].second)[c].copyTo(
          sheet(cv::Rect(kMontageLabel + kMontageGap + static_cast<int>(c) * (o.side + kMontageGap),
                         y, o.side, o.side)));
  }
  return sheet;
}

}  // namespace osr::eval
