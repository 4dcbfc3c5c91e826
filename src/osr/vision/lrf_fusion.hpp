#pragma once
// Fusion of the litter cascade with the LRF (issue 11, ALGORITHMS.md §9): the objects a tilt
// scan segments, projected into the left image with the head's geometry (Eq. 8–10), become
// proposals that the verifier scores, and confirm or refute the camera's detections inside the
// LRF's reach. A confirmed detection carries the object's 3-D centre in Σr.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "osr/core/point_grid.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/vision/litter_cascade.hpp"

namespace osr::vision {

// A body the scan measured (cloud::BottlePosture's fit), in Σr.
struct LrfBody {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // m, the middle of the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit
  double length = 0, radius = 0;                     // m
};

// The box of a body in the left image: the bounding box of its cylinder's rims (Eq. 8–10);
// nullopt when no rim point lies in front of the camera or the box misses the image.
std::optional<cv::Rect2d> body_box_in_left_image(const LrfBody& body,
                                                 const geometry::HeadGeometry& head,
                                                 const geometry::MotorAngles& angles,
                                                 cv::Size image);

// The LRF's reach in the left image: the convex hull of the scan's points (Σr) that project
// into it. Empty when none does.
std::vector<cv::Point2f> scan_reach_in_left_image(const PointGrid& scan,
                                                  const geometry::HeadGeometry& head,
                                                  const geometry::MotorAngles& angles,
                                                  cv::Size image);

// Whether the middle of a box's lower edge (where an object meets the ground) lies inside the
// reach (a hull of at least 3 points).
bool foot_inside_reach(const std::vector<cv::Point2f>& reach, const cv::Rect2d& box);

// The defaults as tuned on seeds 500–539 (docs/vision.md, "Fusion with the LRF").
struct FusionOptions {
  // An LRF body's box (and its copies grown by `grow` on each side) is kept as litter at this
  // vote share: the scan already says something stands on the floor there.
  double lrf_min_confidence = 0.3;
  double grow = 0.1;
  // A detection and a body's box overlapping this much (IoU) are the same object.
  double match_iou = 0.4;
  // A camera detection inside the reach that no body confirms is dropped unless this sure.
  double keep_unconfirmed = 0.75;
  // A confirmed detection takes its body's box (tight, from the geometry) rather than the
  // camera's (which may be a piece of the object, or the object with its shadow).
  bool box_from_body = true;
  // m: detections confirmed by bodies whose centres lie farther apart than this are different
  // objects, and neither suppresses the other (a bottle lying behind a standing one).
  double same_object_m = 0.2;
  // With box_from_body, a confirmed detection still takes its most confident box (a camera
  // proposal, or the body's grown box) when that box's vote share exceeds the body's box's by
  // this much (a body fitted to part of its object).
  double camera_box_margin = 0.1;
  // The kind from the body's shape (body_shape_kind). deg: an axis this close to the floor
  // normal (Σr z) stands (cloud::BottlePostureOptions' 30°).
  double standing_angle_deg = 30;
  // m: the cans of sim/litter_catalog are 122 and 168 mm tall, radius 33 mm; its bottles
  // 135–310 mm, radius 27.5–53 mm. A standing body's height (its top above the floor) and
  // radius tell a can from a bottle (tuning seeds 500–539: cans 117–124 and 168–169 mm, radius
  // 31–36 mm; bottles from 135 mm, those below 185 mm of radius ≤ 29 mm). A lying body's length
  // is the extent of its points, and lying cans and bottles overlap in both: the verifier says.
  double can_min_radius = 0.030, can_max_radius = 0.038;
  double can_max_height = 0.18;
  std::string validate() const;
};

// What a body's shape says of its kind: standing or lying from its axis, and for a standing
// body a can or a bottle from its height and radius (nullopt for a lying one).
struct BodyShapeKind {
  bool standing = false;
  std::optional<bool> can;
};
BodyShapeKind body_shape_kind(const LrfBody& body, const FusionOptions& options = {});

// The kind of a detection its body confirms: a can or a bottle by the shape where it tells,
// else by the verifier; a bottle standing or lying by the body's axis.
LitterKind fused_kind(const LrfBody& body, LitterKind verifier_kind,
                      const FusionOptions& options = {});

struct FusedDetection {
  LitterDetection detection;
  std::optional<Eigen::Vector3d> centre_robot;  // Σr, m: the confirming body's centre
  bool inside_reach = false;
};

// The fusion's two steps, for callers that score what came between them.
// (1) Every box the verifier scores: the camera's proposals, then each body's box and a copy
// grown by options.grow; a body's box at lrf_min_confidence or more is lifted to the camera's
// threshold (the scan already says something stands on the floor there) and takes the body's
// fused_kind.
struct FusionScores {
  std::vector<ScoredBox> scored;
  std::vector<std::optional<cv::Rect2d>> body_boxes;  // per body
  // Per body: the verifier's vote share on its box (0 without one); empty: not known.
  std::vector<double> body_confidence;
  std::vector<cv::Point2f> reach;  // scan_reach_in_left_image
};
FusionScores score_with_bodies(const cv::Mat& bgr, const LitterVerifier& verifier,
                               const CascadeOptions& cascade, const std::vector<LrfBody>& bodies,
                               const PointGrid& scan, const geometry::HeadGeometry& head,
                               const geometry::MotorAngles& angles,
                               const FusionOptions& options = {},
                               const BoxRefiner* refiner = nullptr);
// (2) The detections. A body whose box some scored box at the camera's threshold overlaps (at
// match_iou or more) confirms it: one detection with the body's centre, fused_kind, the most
// confident such box's confidence, and the body's box (box_from_body) or that box. The scored
// boxes no body confirms are refuted inside the reach below keep_unconfirmed. NMS and the
// piece rule then rank the confirmed before the unconfirmed (a piece of another object does
// not suppress a body's object), each most confident first; two confirmed by bodies farther
// apart than same_object_m don't suppress each other.
std::vector<FusedDetection> confirm_with_bodies(const FusionScores& scores,
                                                const std::vector<LrfBody>& bodies,
                                                const CascadeOptions& cascade,
                                                const FusionOptions& options = {});

// The cascade on `bgr` with the bodies as extra proposals, then confirmation and refutation.
std::vector<FusedDetection> detect_litter_fused(
    const cv::Mat& bgr, const LitterVerifier& verifier, const CascadeOptions& cascade,
    const std::vector<LrfBody>& bodies, const PointGrid& scan, const geometry::HeadGeometry& head,
    const geometry::MotorAngles& angles, const FusionOptions& options = {},
    const BoxRefiner* refiner = nullptr);

}  // namespace osr::vision
