#include "osr/vision/object_identities.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "osr/core/error.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {

std::string IdentityOptions::validate() const {
  if (!(gate > 0)) return "gate must be > 0";
  if (!(max_area_ratio >= 1)) return "max_area_ratio must be >= 1";
  if (forget_after_frames < 1) return "forget_after_frames must be >= 1";
  if (!(velocity_smoothing > 0 && velocity_smoothing <= 1))
    return "velocity_smoothing must lie in (0, 1]";
  return {};
}

ObjectIdentities::ObjectIdentities(const IdentityOptions& options) : options_(options) {
  require_valid(options_, "ObjectIdentities");
}

cv::Rect2d ObjectIdentities::predicted_box(const KnownObject& o, int frame) const {
  // Constant velocity, but not for ever: a long occlusion says little about where it went.
  const double dt = std::min(frame - o.last_seen, 30);
  return o.box + cv::Point2d(o.velocity * dt);
}

std::vector<int> ObjectIdentities::associate(const std::vector<cv::Rect2d>& boxes, int frame,
                                             int exclude) {
  forget_old(frame);
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // distance / gate, box, object
  for (size_t b = 0; b < boxes.size(); ++b)
    for (size_t k = 0; k < objects_.size(); ++k) {
      if (objects_[k].id == exclude) continue;
      const cv::Rect2d p = predicted_box(objects_[k], frame);
      const double d = cv::norm(box_centre(boxes[b]) - box_centre(p));
      const double limit = options_.gate * std::max(p.width, p.height);
      const double ratio = boxes[b].area() / std::max(p.area(), 1e-9);
      if (d <= limit && ratio <= options_.max_area_ratio && ratio >= 1 / options_.max_area_ratio)
        pairs.emplace_back(d / limit, b, k);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> ids(boxes.size(), 0);
  std::vector<bool> taken(objects_.size(), false);
  for (const auto& [score, b, k] : pairs) {
    if (ids[b] != 0 || taken[k]) continue;
    ids[b] = objects_[k].id;
    taken[k] = true;
  }
  for (size_t b = 0; b < boxes.size(); ++b) {
    if (ids[b] != 0)
      update(ids[b], boxes[b], frame);
    else
      ids[b] = add(boxes[b], frame);
  }
  return ids;
}

void ObjectIdentities::update(int id, const cv::Rect2d& box, int frame) {
  for (KnownObject& o : objects_) {
    if (o.id != id) continue;
    if (frame > o.last_seen) {
      const cv::Point2d v = (box_centre(box) - box_centre(o.box)) * (1.0 / (frame - o.last_seen));
      const double a = options_.velocity_smoothing;
      o.velocity = o.velocity * (1 - a) + v * a;
    }
    o.box = box;
    o.last_seen = frame;
    return;
  }
  objects_.push_back({id, box, {}, frame});
  next_id_ = std::max(next_id_, id + 1);
}

int ObjectIdentities::add(const cv::Rect2d& box, int frame) {
  const int id = next_id_++;
  objects_.push_back({id, box, {}, frame});
  return id;
}

const KnownObject* ObjectIdentities::find(int id) const {
  for (const KnownObject& o : objects_)
    if (o.id == id) return &o;
  return nullptr;
}

void ObjectIdentities::forget_old(int frame) {
  std::erase_if(objects_, [&](const KnownObject& o) {
    return frame - o.last_seen > options_.forget_after_frames;
  });
}

}  // namespace osr::vision
