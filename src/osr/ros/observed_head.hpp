#pragma once
// A head::SensorHead that passes every call to another head and tells an observer about each
// scan line, stereo frame and motor move as it happens. Whatever runs on it — a tilt sweep, the
// pipeline — is published or recorded while it runs, without knowing.

#include "osr/head/sensor_head.hpp"

namespace osr::ros {

class HeadObserver {
 public:
  virtual ~HeadObserver() = default;
  virtual void on_scan(const lrf::RawScanLine& line) = 0;
  virtual void on_frame(const head::StereoFrame& frame) = 0;
  // The head stood still at `angles` at head time `time` (after a move).
  virtual void on_angles(const geometry::MotorAngles& angles, head::Duration time) = 0;
};

class ObservedHead : public head::SensorHead {
 public:
  ObservedHead(head::SensorHead& inner, HeadObserver& observer)
      : inner_(inner), observer_(observer) {}

  const geometry::HeadGeometry& geometry() const override { return inner_.geometry(); }
  const UrgParameters& urg() const override { return inner_.urg(); }
  head::Duration now() const override { return inner_.now(); }
  void wait(head::Duration duration) override { inner_.wait(duration); }
  geometry::MotorAngles angles() const override { return inner_.angles(); }
  std::optional<head::Duration> move_to(const geometry::MotorAngles& target) override;
  head::StereoFrame grab_stereo() override;
  lrf::RawScanLine scan() override;

 private:
  head::SensorHead& inner_;
  HeadObserver& observer_;
};

}  // namespace osr::ros
