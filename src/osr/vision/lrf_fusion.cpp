#include "osr/vision/lrf_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/geometry/transform.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

std::string FusionOptions::validate() const {
  if (!(lrf_min_confidence >= 0 && lrf_min_confidence <= 1))
    return "lrf_min_confidence must lie in [0, 1]";
  if (!(grow >= 0 && grow <= 1)) return "grow must lie in [0, 1]";
  if (!(match_iou > 0 && match_iou <= 1)) return "match_iou must lie in (0, 1]";
  if (!(keep_unconfirmed >= 0 && keep_unconfirmed <= 1))
    return "keep_unconfirmed must lie in [0, 1]";
  if (!(same_object_m >= 0)) return "same_object_m must be >= 0";
  if (!(camera_box_margin >= 0)) return "camera_box_margin must be >= 0";
  if (!(standing_angle_deg > 0 && standing_angle_deg < 90))
    return "standing_angle_deg must lie in (0, 90)";
  if (!(can_min_radius > 0 && can_max_radius >= can_min_radius))
    return "can_min_radius must be > 0 and can_max_radius >= can_min_radius";
  if (!(can_max_height > 0)) return "can_max_height must be > 0";
  return {};
}

BodyShapeKind body_shape_kind(const LrfBody& body, const FusionOptions& o) {
  BodyShapeKind k;
  const double up = std::abs(body.axis.normalized().z());
  k.standing = up >= std::cos(o.standing_angle_deg * std::numbers::pi / 180);
  if (k.standing)
    k.can = body.radius >= o.can_min_radius && body.radius <= o.can_max_radius &&
            body.length <= o.can_max_height;
  return k;
}

LitterKind fused_kind(const LrfBody& body, LitterKind verifier_kind, const FusionOptions& o) {
  const BodyShapeKind k = body_shape_kind(body, o);
  if (k.can.value_or(verifier_kind == LitterKind::kCan)) return LitterKind::kCan;
  return k.standing ? LitterKind::kBottleStanding : LitterKind::kBottleLying;
}

namespace {

// The pixel of a Σr point in the left image, in front of the camera (unbounded).
class LeftProjector {
 public:
  LeftProjector(const geometry::HeadGeometry& head, const geometry::MotorAngles& angles)
      : camera_from_robot_(geometry::inverse(head.robot_from_left_camera(angles))),
        camera_(head.left_intrinsics) {}
  std::optional<cv::Point2d> operator()(const Eigen::Vector3d& p_robot) const {
    const geometry::Projection p = camera_.project_unbounded(camera_from_robot_ * p_robot);
    if (p.status != geometry::ProjectionStatus::kOk) return std::nullopt;
    return cv::Point2d(p.pixel.x(), p.pixel.y());
  }

 private:
  geometry::Transform camera_from_robot_;
  geometry::PinholeCamera camera_;
};

cv::Rect grown(const cv::Rect2d& b, double share, cv::Size image) {
  const cv::Rect2d g(b.x - share * b.width, b.y - share * b.height, b.width * (1 + 2 * share),
                     b.height * (1 + 2 * share));
  return cv::Rect(g) & cv::Rect(0, 0, image.width, image.height);
}

}  // namespace

bool foot_inside_reach(const std::vector<cv::Point2f>& reach, const cv::Rect2d& box) {
  if (reach.size() < 3) return false;
  const cv::Point2f foot(static_cast<float>(box.x + box.width / 2),
                         static_cast<float>(box.y + box.height));
  return cv::pointPolygonTest(reach, foot, false) >= 0;
}

std::optional<cv::Rect2d> body_box_in_left_image(const LrfBody& body,
                                                 const geometry::HeadGeometry& head,
                                                 const geometry::MotorAngles& angles,
                                                 cv::Size image) {
  const LeftProjector left_pixel_of(head, angles);
  const Eigen::Vector3d axis = body.axis.normalized();
  // Two directions across the axis.
  const Eigen::Vector3d any =
      std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = axis.cross(any).normalized(), e2 = axis.cross(e1);
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  int seen = 0;
  constexpr int kRimPoints = 24;
  for (double end : {-0.5, 0.5})
    for (int k = 0; k < kRimPoints; ++k) {
      const double a = 2 * std::numbers::pi * k / kRimPoints;
      const Eigen::Vector3d p = body.centre + end * body.length * axis +
                                body.radius * (std::cos(a) * e1 + std::sin(a) * e2);
      const auto px = left_pixel_of(p);
      if (!px) continue;
      ++seen;
      u0 = std::min(u0, px->x), u1 = std::max(u1, px->x);
      v0 = std::min(v0, px->y), v1 = std::max(v1, px->y);
    }
  if (seen == 0) return std::nullopt;
  // Pixel centres at integers: the box spans half a pixel beyond them.
  const cv::Rect2d box(u0 - 0.5, v0 - 0.5, u1 - u0 + 1, v1 - v0 + 1);
  if ((box & cv::Rect2d(0, 0, image.width, image.height)).area() <= 0) return std::nullopt;
  return box;
}

std::vector<cv::Point2f> scan_reach_in_left_image(const PointGrid& scan,
                                                  const geometry::HeadGeometry& head,
                                                  const geometry::MotorAngles& angles,
                                                  cv::Size image) {
  const LeftProjector left_pixel_of(head, angles);
  std::vector<cv::Point2f> pixels;
  for (const Eigen::Vector3f& p : scan.points) {
    if (!p.allFinite()) continue;
    const auto px = left_pixel_of(p.cast<double>());
    if (px && px->x >= 0 && px->y >= 0 && px->x < image.width && px->y < image.height)
      pixels.emplace_back(static_cast<float>(px->x), static_cast<float>(px->y));
  }
  std::vector<cv::Point2f> hull;
  if (pixels.size() >= 3) cv::convexHull(pixels, hull);
  return hull;
}

FusionScores score_with_bodies(const cv::Mat& bgr, const LitterVerifier& verifier,
                               const CascadeOptions& cascade, const std::vector<LrfBody>& bodies,
                               const PointGrid& scan, const geometry::HeadGeometry& head,
                               const geometry::MotorAngles& angles, const FusionOptions& o,
                               const BoxRefiner* refiner) {
  require_valid(o, "score_with_bodies");
  require_valid(cascade, "score_with_bodies");
  const cv::Size image = bgr.size();
  FusionScores out;
  out.reach = scan_reach_in_left_image(scan, head, angles, image);
  out.scored = score_proposals(bgr, verifier, cascade, refiner);
  for (const LrfBody& body : bodies) {
    out.body_boxes.push_back(body_box_in_left_image(body, head, angles, image));
    out.body_confidence.push_back(0);
    if (!out.body_boxes.back()) continue;
    for (double share : {0.0, o.grow}) {
      const cv::Rect box = grown(*out.body_boxes.back(), share, image);
      if (box.width < 4 || box.height < 4) continue;
      ScoredBox s{box, verifier.classify(bgr, box)};
      if (share == 0) out.body_confidence.back() = s.verdict.confidence;
      if (s.verdict.confidence >= o.lrf_min_confidence)
        s.verdict.confidence = std::max(s.verdict.confidence, cascade.min_confidence);
      s.verdict.kind = fused_kind(body, s.verdict.kind, o);
      out.scored.push_back(s);
    }
  }
  return out;
}

std::vector<FusedDetection> confirm_with_bodies(const FusionScores& scores,
                                                const std::vector<LrfBody>& bodies,
                                                const CascadeOptions& cascade,
                                                const FusionOptions& o) {
  require_valid(o, "confirm_with_bodies");
  require_valid(cascade, "confirm_with_bodies");
  OSR_CHECK(scores.body_boxes.size() == bodies.size(),
            "confirm_with_bodies: the scores are of other bodies");
  std::vector<const ScoredBox*> above;  // at the camera's threshold, most confident first
  for (const ScoredBox& s : scores.scored)
    if (s.verdict.confidence >= cascade.min_confidence) above.push_back(&s);
  std::stable_sort(above.begin(), above.end(), [](const ScoredBox* a, const ScoredBox* b) {
    return a->verdict.confidence > b->verdict.confidence;
  });
  auto fused = [&](const cv::Rect2d& box, LitterKind kind, double confidence) {
    FusedDetection f;
    f.detection = {box, kind, confidence};
    f.inside_reach = foot_inside_reach(scores.reach, box);
    return f;
  };
  std::vector<FusedDetection> confirmed, unconfirmed;
  std::vector<bool> confirms(above.size(), false);
  for (size_t k = 0; k < bodies.size(); ++k) {
    if (!scores.body_boxes[k]) continue;
    const cv::Rect2d& body_box = *scores.body_boxes[k];
    std::optional<size_t> best;  // the most confident box the body confirms
    for (size_t i = 0; i < above.size(); ++i)
      if (intersection_over_union(cv::Rect2d(above[i]->box), body_box) >= o.match_iou) {
        confirms[i] = true;
        if (!best) best = i;
      }
    if (!best) continue;
    const ScoredBox& s = *above[*best];
    const bool camera_surer =
        k < scores.body_confidence.size() &&
        s.verdict.confidence >= scores.body_confidence[k] + o.camera_box_margin;
    confirmed.push_back(fused(o.box_from_body && !camera_surer ? body_box : cv::Rect2d(s.box),
                              fused_kind(bodies[k], s.verdict.kind, o), s.verdict.confidence));
    confirmed.back().centre_robot = bodies[k].centre;
  }
  for (size_t i = 0; i < above.size(); ++i) {
    if (confirms[i]) continue;
    FusedDetection f = fused(above[i]->box, above[i]->verdict.kind, above[i]->verdict.confidence);
    if (!f.inside_reach || f.detection.confidence >= o.keep_unconfirmed) unconfirmed.push_back(f);
  }
  std::stable_sort(confirmed.begin(), confirmed.end(), [](const auto& a, const auto& b) {
    return a.detection.confidence > b.detection.confidence;
  });
  std::vector<FusedDetection> ranked = std::move(confirmed);
  ranked.insert(ranked.end(), unconfirmed.begin(), unconfirmed.end());
  std::vector<cv::Rect2d> boxes;
  for (const FusedDetection& f : ranked) boxes.push_back(f.detection.box);
  std::vector<FusedDetection> out;
  auto distinct = [&](size_t i, size_t k) {
    const auto &a = ranked[i].centre_robot, &b = ranked[k].centre_robot;
    return a && b && (*a - *b).norm() > o.same_object_m;
  };
  for (size_t i : suppress_overlaps(boxes, cascade, distinct)) out.push_back(ranked[i]);
  return out;
}

std::vector<FusedDetection> detect_litter_fused(
    const cv::Mat& bgr, const LitterVerifier& verifier, const CascadeOptions& cascade,
    const std::vector<LrfBody>& bodies, const PointGrid& scan, const geometry::HeadGeometry& head,
    const geometry::MotorAngles& angles, const FusionOptions& o, const BoxRefiner* refiner) {
  return confirm_with_bodies(
      score_with_bodies(bgr, verifier, cascade, bodies, scan, head, angles, o, refiner), bodies,
      cascade, o);
}

}  // namespace osr::vision
