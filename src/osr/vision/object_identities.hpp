#pragma once
// Identities of the objects the detector reports, kept across frames and across occlusions:
// each known object remembers its last box and its image velocity, and a new detection takes
// the identity of the known object whose predicted box it lands nearest (within a gate), so a
// target that comes back where expected keeps its id and other litter keeps its own.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::vision {

struct IdentityOptions {
  // A detection matches a known object when its centre lies within gate × the object's larger
  // side of the predicted centre and its area within a factor max_area_ratio of the object's.
  double gate = 1.0;
  double max_area_ratio = 2.5;
  int forget_after_frames = 150;    // objects unseen this long are forgotten
  double velocity_smoothing = 0.5;  // weight of the newest velocity, (0, 1]
  std::string validate() const;
};

struct KnownObject {
  int id = 0;
  cv::Rect2d box;        // last seen (frame pixels)
  cv::Point2d velocity;  // px per frame, smoothed
  int last_seen = 0;     // frame index
};

class ObjectIdentities {
 public:
  // Throws InvalidOptions on invalid options.
  explicit ObjectIdentities(const IdentityOptions& options = {});

  // The ids of `boxes` (same order) seen at frame `frame`: known objects matched greedily by
  // distance to their predicted centres, new ids for the rest. Matched objects are updated.
  // Object `exclude` (say, the target the tracker holds) takes part in no match.
  std::vector<int> associate(const std::vector<cv::Rect2d>& boxes, int frame, int exclude = 0);
  // Records that object `id` is at `box` at `frame` (unknown ids are added under that id).
  void update(int id, const cv::Rect2d& box, int frame);
  // A new object; returns its id.
  int add(const cv::Rect2d& box, int frame);
  // Where object `id` is expected at `frame`; nullptr when unknown.
  const KnownObject* find(int id) const;
  cv::Rect2d predicted_box(const KnownObject& object, int frame) const;
  const std::vector<KnownObject>& objects() const { return objects_; }

 private:
  void forget_old(int frame);
  IdentityOptions options_;
  std::vector<KnownObject> objects_;
  int next_id_ = 1;
};

}  // namespace osr::vision
