#include "osr/pipeline/stereo_check.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "osr/core/error.hpp"
#include "osr/stereo/rectification.hpp"

namespace osr::pipeline {

std::string StereoCheckOptions::validate() const {
  if (!(min_depth_m > 0)) return "min_depth_m must be > 0";
  if (!(min_centre_height_m >= 0)) return "min_centre_height_m must be >= 0";
  if (threads < 1) return "threads must be >= 1";
  return target.validate();
}

StereoCheck stereo_check(const geometry::HeadGeometry& head, const StereoCheckOptions& options) {
  require_valid(options, "stereo_check");
  auto rectifier = std::make_shared<const stereo::Rectifier>(head.stereo_rig());
  const stereo::RectifiedGeometry& rg = rectifier->geometry();
  stereo::MatcherOptions matcher;
  matcher.threads = options.threads;
  matcher.fill_holes = false;  // the target's points are checked pixels, not guesses
  matcher.max_disparity =
      std::clamp(static_cast<int>(std::ceil(rg.focal_px * rg.baseline_m / options.min_depth_m)), 1,
                 rg.width - 1);
  return [rectifier, matcher, head, o = options](
             const head::StereoFrame& frame,
             const cv::Rect2d& box) -> std::optional<Eigen::Vector3d> {
    const stereo::RectifiedPair pair = rectifier->rectify(frame.left, frame.right);
    const stereo::RectifiedGeometry& g = rectifier->geometry();
    const Eigen::Vector2d a = rectifier->to_rectified_left({box.x, box.y});
    const Eigen::Vector2d b = rectifier->to_rectified_left({box.x + box.width, box.y + box.height});
    const cv::Rect2d r = cv::Rect2d(cv::Point2d(a.x(), a.y()), cv::Point2d(b.x(), b.y())) &
                         cv::Rect2d(0, 0, g.width, g.height);
    if (r.width < 2 || r.height < 2) return std::nullopt;
    // Only the rows of the box and its ring are matched, over the columns their matches can
    // come from (up to D to the left): both images cropped at the same columns keep every
    // disparity, and the geometry's principal point moves with the crop.
    const double mx = o.target.ring * r.width + 2, my = o.target.ring * r.height + 2;
    const int x0 = std::max(0, static_cast<int>(std::floor(r.x - mx)) - matcher.max_disparity);
    const int x1 = std::min(g.width, static_cast<int>(std::ceil(r.br().x + mx)));
    const int y0 = std::max(0, static_cast<int>(std::floor(r.y - my)));
    const int y1 = std::min(g.height, static_cast<int>(std::ceil(r.br().y + my)));
    const cv::Rect crop(x0, y0, x1 - x0, y1 - y0);
    stereo::MatcherOptions m_opt = matcher;
    m_opt.max_disparity = std::min(matcher.max_disparity, crop.width - 1);
    if (m_opt.max_disparity < 1) return std::nullopt;
    const cv::Mat disparity =
        stereo::match_stereo(pair.left(crop).clone(), pair.right(crop).clone(), m_opt);
    stereo::RectifiedGeometry cropped = g;
    cropped.width = crop.width;
    cropped.height = crop.height;
    cropped.cx -= x0;
    cropped.cy -= y0;
    const auto m =
        stereo::measure_target(disparity, cropped, head.robot_from_left_camera(frame.angles),
                               {r.x - x0, r.y - y0, r.width, r.height}, o.target);
    if (!m || m->centre_robot.z() < o.min_centre_height_m) return std::nullopt;
    return m->centre_robot;
  };
}

}  // namespace osr::pipeline
