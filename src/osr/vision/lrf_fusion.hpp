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

struct FusionOptions {
  // An LRF body's box (and its copies grown by `grow` on each side) is kept as litter at this
  // vote share: the scan already says something stands on the floor there.
  double lrf_min_confidence = 0.3;
  double grow = 0.1;
  // A detection and a body's box overlapping this much (IoU) are the same object.
  double match_iou = 0.3;
  // A camera detection inside the reach that no body confirms is dropped unless this sure.
  double keep_unconfirmed = 0.85;
  std::string validate() const;
};

struct FusedDetection {
  LitterDetection detection;
  std::optional<Eigen::Vector3d> centre_robot;  // Σr, m: the confirming body's centre
  bool inside_reach = false;
};

// The fusion's two steps, for callers that score what came between them.
// (1) Every box the verifier scores: the camera's proposals, then each body's box and a copy
// grown by options.grow; a body's box at lrf_min_confidence or more is lifted to the camera's
// threshold (the scan already says something stands on the floor there).
struct FusionScores {
  std::vector<ScoredBox> scored;
  std::vector<std::optional<cv::Rect2d>> body_boxes;  // per body
  std::vector<cv::Point2f> reach;                     // scan_reach_in_left_image
};
FusionScores score_with_bodies(const cv::Mat& bgr, const LitterVerifier& verifier,
                               const CascadeOptions& cascade, const std::vector<LrfBody>& bodies,
                               const PointGrid& scan, const geometry::HeadGeometry& head,
                               const geometry::MotorAngles& angles,
                               const FusionOptions& options = {});
// (2) The selected detections, each confirmed by the body whose box it overlaps most (at
// match_iou or more; it takes that body's centre), or refuted: one inside the reach that no
// body confirms is dropped below keep_unconfirmed.
std::vector<FusedDetection> confirm_with_bodies(const FusionScores& scores,
                                                const std::vector<LrfBody>& bodies,
                                                const CascadeOptions& cascade,
                                                const FusionOptions& options = {});

// The cascade on `bgr` with the bodies as extra proposals, then confirmation and refutation.
std::vector<FusedDetection> detect_litter_fused(
    const cv::Mat& bgr, const LitterVerifier& verifier, const CascadeOptions& cascade,
    const std::vector<LrfBody>& bodies, const PointGrid& scan, const geometry::HeadGeometry& head,
    const geometry::MotorAngles& angles, const FusionOptions& options = {});

}  // namespace osr::vision
