#include "osr/ros/bag_head.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <vector>

#include "osr/core/error.hpp"
#include "osr/io/config_error.hpp"
#include "osr/ros/message_writer.hpp"
#include "osr/ros/ros_messages.hpp"

namespace osr::ros {
namespace {

using Nanos = std::int64_t;  // a ROS stamp in nanoseconds

// A recorded LRF line: its stamp, ranges, and where it lies among the sweeps.
struct ReplayLine {
  Nanos stamp = 0;
  std::vector<std::uint16_t> ranges_mm;
  int sweep = 0;     // lines between two cloud stamps form one sweep
  int in_sweep = 0;  // its row in that sweep
};

struct ReplayFrame {
  Nanos stamp = 0;
  rosbag::MessageInstance left, right;  // read when grabbed (images are large)
};

// One recorded item in time order: a line or a stereo pair.
struct ReplayItem {
  Nanos stamp = 0;
  bool frame = false;
  std::size_t index = 0;  // into lines or frames
};

// α, β, γ of R = R_Z(α)R_Y(β)R_X(γ) (Eq. 2); β within ±90°, as the tilt motor's range is.
geometry::MotorAngles replay_angles_from_rotation(const Eigen::Matrix3d& r) {
  geometry::MotorAngles a;
  a.beta = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  a.alpha = std::atan2(r(1, 0), r(0, 0));
  a.gamma = std::atan2(r(2, 1), r(2, 2));
  return a;
}

// The range of a LaserScan entry back in mm; NaN (no measurement, REP 117) becomes 0, an error
// code below DMIN: the URG's own code is not in a LaserScan.
std::uint16_t replay_range_mm(float r) {
  if (!std::isfinite(r)) return 0;
  return static_cast<std::uint16_t>(std::clamp<long>(std::lround(r * 1000.0), 0, 65535));
}

bool replay_close(double a, double b) {
  return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b));
}

}  // namespace

struct BagHead::Impl {
  std::string path;
  geometry::HeadGeometry geometry;
  UrgParameters urg;
  rosbag::Bag bag;
  FrameIds frames_ids;

  std::vector<ReplayLine> lines;
  std::vector<ReplayFrame> frames;
  std::vector<Nanos> clouds;                         // stamps of the recorded sweeps
  std::map<Nanos, geometry::MotorAngles> angles_at;  // robot → lrf on /tf
  std::vector<ReplayItem> items;
  Nanos origin = 0, last = 0;

  // The replay's position: the clock (since origin), the next item, the last line returned.
  Nanos now = 0;
  std::size_t next = 0;
  long last_line = -1;
  int commands = 0;

  [[noreturn]] void fail(const std::string& topic, const std::string& why) const {
    throw io::InputError(path, topic, why);
  }

  void open() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) fail("", "not a file");
    try {
      bag.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
      fail("", std::string("not a readable ROS bag: ") + e.what());
    }
  }

  void check_camera(const sensor_msgs::CameraInfo& info, const geometry::CameraIntrinsics& k,
                    double baseline, const char* topic) const {
    if (static_cast<int>(info.width) != k.width || static_cast<int>(info.height) != k.height)
      fail(topic, "the recorded images are " + std::to_string(info.width) + "x" +
                      std::to_string(info.height) + ", the head config's " +
                      std::to_string(k.width) + "x" + std::to_string(k.height) +
                      " (replay with the --config it was recorded with)");
    const sensor_msgs::CameraInfo expected = to_camera_info(k, baseline, "", {});
    for (std::size_t i = 0; i < 9; ++i)
      if (!replay_close(info.K[i], expected.K[i]))
        fail(topic,
             "the camera matrix K differs from the head config's (replay with the "
             "--config it was recorded with)");
  }

  void read_lrf(const sensor_msgs::LaserScan& s) {
    const int steps = urg.last_step - urg.first_step + 1;
    if (static_cast<int>(s.ranges.size()) != steps ||
        !replay_close(s.angle_min, static_cast<float>(urg.step_angle(urg.first_step))))
      fail(Topics::kScan, "a line has " + std::to_string(s.ranges.size()) + " ranges from " +
                              std::to_string(s.angle_min) + " rad, the URG's steps " +
                              std::to_string(urg.first_step) + ".." +
                              std::to_string(urg.last_step) + " expected");
    ReplayLine line;
    line.stamp = static_cast<Nanos>(s.header.stamp.toNSec());
    line.ranges_mm.reserve(s.ranges.size());
    for (float r : s.ranges) line.ranges_mm.push_back(replay_range_mm(r));
    lines.push_back(std::move(line));
  }

  void read_tf(const tf2_msgs::TFMessage& tf) {
    for (const geometry_msgs::TransformStamped& t : tf.transforms) {
      if (t.header.frame_id != frames_ids.robot || t.child_frame_id != frames_ids.lrf) continue;
      const auto& q = t.transform.rotation;
      const Eigen::Matrix3d r = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().matrix();
      const geometry::MotorAngles a = replay_angles_from_rotation(r);
      const Eigen::Vector3d p(t.transform.translation.x, t.transform.translation.y,
                              t.transform.translation.z);
      if ((p - geometry.kinematics.robot_from_lrf(a).translation()).norm() > 1e-3)
        fail(Topics::kTf,
             "robot -> lrf lies " +
                 std::to_string((p - geometry.kinematics.robot_from_lrf(a).translation()).norm()) +
                 " m from the head config's pivot (replay with the --config it was "
                 "recorded with)");
      angles_at[static_cast<Nanos>(t.header.stamp.toNSec())] = a;
    }
  }

  void read() {
    std::map<Nanos, rosbag::MessageInstance> lefts, rights;
    bool left_info = false, right_info = false;
    const double baseline = geometry.stereo_rig().baseline();
    try {
      rosbag::View view(bag);
      for (const rosbag::MessageInstance& m : view) {
        const std::string& topic = m.getTopic();
        const auto expect = [&](auto message, const char* type) {
          if (!message) fail(topic, std::string("is not ") + type);
          return message;
        };
        if (topic == Topics::kScan) {
          read_lrf(*expect(m.instantiate<sensor_msgs::LaserScan>(), "sensor_msgs/LaserScan"));
        } else if (topic == Topics::kTf) {
          read_tf(*expect(m.instantiate<tf2_msgs::TFMessage>(), "tf2_msgs/TFMessage"));
        } else if (topic == Topics::kCloud) {
          // Only the stamp: the header is read, the cloud itself is not kept.
          const auto c =
              expect(m.instantiate<sensor_msgs::PointCloud2>(), "sensor_msgs/PointCloud2");
          clouds.push_back(static_cast<Nanos>(c->header.stamp.toNSec()));
        } else if (topic == Topics::kLeftImage || topic == Topics::kRightImage) {
          if (m.getDataType() != "sensor_msgs/Image") fail(topic, "is not sensor_msgs/Image");
          // The bag's time is the header stamp (BagWriter writes it so); pairs share it.
          (topic == Topics::kLeftImage ? lefts : rights)
              .emplace(static_cast<Nanos>(m.getTime().toNSec()), m);
        } else if (topic == Topics::kLeftInfo && !left_info) {
          check_camera(*expect(m.instantiate<sensor_msgs::CameraInfo>(), "sensor_msgs/CameraInfo"),
                       geometry.left_intrinsics, 0.0, Topics::kLeftInfo);
          left_info = true;
        } else if (topic == Topics::kRightInfo && !right_info) {
          check_camera(*expect(m.instantiate<sensor_msgs::CameraInfo>(), "sensor_msgs/CameraInfo"),
                       geometry.right_intrinsics, baseline, Topics::kRightInfo);
          right_info = true;
        }
      }
    } catch (const rosbag::BagException& e) {
      fail("", std::string("cannot read the bag: ") + e.what());
    }
    const auto need = [&](bool present, const char* topic) {
      if (!present) fail(topic, "the bag holds no message on this topic (osr record writes it)");
    };
    need(!lines.empty(), Topics::kScan);
    need(!angles_at.empty(), Topics::kTf);
    need(!clouds.empty(), Topics::kCloud);
    need(!lefts.empty(), Topics::kLeftImage);
    need(!rights.empty(), Topics::kRightImage);
    need(left_info, Topics::kLeftInfo);
    need(right_info, Topics::kRightInfo);
    for (const auto& [stamp, left] : lefts)
      if (auto right = rights.find(stamp); right != rights.end())
        frames.push_back({stamp, left, right->second});
    if (frames.empty()) fail(Topics::kRightImage, "no right image shares a stamp with a left one");
    index();
  }

  // The items in time order, the sweeps' rows, and the clock's origin.
  void index() {
    std::stable_sort(lines.begin(), lines.end(),
                     [](const ReplayLine& a, const ReplayLine& b) { return a.stamp < b.stamp; });
    std::sort(clouds.begin(), clouds.end());
    for (std::size_t i = 0; i < lines.size(); ++i) {
      ReplayLine& l = lines[i];
      l.sweep = static_cast<int>(std::lower_bound(clouds.begin(), clouds.end(), l.stamp) -
                                 clouds.begin());
      l.in_sweep = i > 0 && lines[i - 1].sweep == l.sweep ? lines[i - 1].in_sweep + 1 : 0;
      items.push_back({l.stamp, false, i});
    }
    for (std::size_t i = 0; i < frames.size(); ++i) items.push_back({frames[i].stamp, true, i});
    std::stable_sort(items.begin(), items.end(),
                     [](const ReplayItem& a, const ReplayItem& b) { return a.stamp < b.stamp; });
    origin = std::min(items.front().stamp, angles_at.begin()->first);
    last = std::max(items.back().stamp, angles_at.rbegin()->first);
  }

  // The recorded angles at a stamp: the tf written with it, or the last one before.
  geometry::MotorAngles angles_for(Nanos stamp) const {
    auto it = angles_at.upper_bound(stamp);
    if (it == angles_at.begin()) return it->second;
    return std::prev(it)->second;
  }

  // The first item of the kind at or after the clock, from the cursor on.
  std::size_t find(bool frame) const {
    std::size_t i = next;
    while (i < items.size() && (items[i].frame != frame || items[i].stamp - origin < now)) ++i;
    return i;
  }

  void take(std::size_t i) {
    next = i + 1;
    now = std::max(now, items[i].stamp - origin);
  }
};

BagHead::BagHead(const std::string& path, const geometry::HeadGeometry& geometry,
                 const UrgParameters& urg)
    : impl_(std::make_unique<Impl>()) {
  require_valid(geometry, "BagHead");
  impl_->path = path;
  impl_->geometry = geometry;
  impl_->urg = urg;
  impl_->open();
  impl_->read();
}

BagHead::~BagHead() = default;

const geometry::HeadGeometry& BagHead::geometry() const { return impl_->geometry; }
const UrgParameters& BagHead::urg() const { return impl_->urg; }
head::Duration BagHead::now() const { return head::Duration(impl_->now); }
void BagHead::wait(head::Duration duration) {
  if (duration.count() > 0) impl_->now += duration.count();
}

geometry::MotorAngles BagHead::angles() const {
  return impl_->angles_for(impl_->origin + impl_->now);
}

std::optional<head::Duration> BagHead::move_to(const geometry::MotorAngles& target) {
  ++impl_->commands;
  if (!impl_->geometry.kinematics.within_limits(target)) return std::nullopt;
  return head::Duration(0);
}

head::StereoFrame BagHead::grab_stereo() {
  Impl& m = *impl_;
  const std::size_t i = m.find(true);
  if (i == m.items.size()) throw RecordingEnded("the recording holds no further stereo frame");
  m.take(i);
  const ReplayFrame& f = m.frames[m.items[i].index];
  const auto image = [&](const rosbag::MessageInstance& mi) {
    const auto msg = mi.instantiate<sensor_msgs::Image>();
    if (!msg) m.fail(mi.getTopic(), "is not sensor_msgs/Image");
    try {
      return from_image(*msg);
    } catch (const ContractViolation& e) {
      m.fail(mi.getTopic(), e.what());
    }
  };
  head::StereoFrame frame;
  frame.left = image(f.left);
  frame.right = image(f.right);
  frame.time = head::Duration(f.stamp - m.origin);
  frame.angles = m.angles_for(f.stamp);
  return frame;
}

lrf::RawScanLine BagHead::scan() {
  Impl& m = *impl_;
  std::size_t i = m.find(false);
  // Not the next row of the sweep scanned last: start at the next sweep's first row.
  while (i < m.items.size()) {
    const ReplayLine& l = m.lines[m.items[i].index];
    if (!m.items[i].frame &&
        (l.in_sweep == 0 || static_cast<long>(m.items[i].index) == m.last_line + 1))
      break;
    ++i;
  }
  if (i == m.items.size()) throw RecordingEnded("the recording holds no further LRF line");
  m.take(i);
  m.last_line = static_cast<long>(m.items[i].index);
  const ReplayLine& l = m.lines[m.items[i].index];
  const geometry::MotorAngles a = m.angles_for(l.stamp);
  lrf::RawScanLine line;
  line.time_s = head::to_seconds(head::Duration(l.stamp - m.origin));
  line.pan = a.alpha;
  line.tilt_start = line.tilt_end = a.beta;  // one tf per line: the head stood still
  line.roll = a.gamma;
  line.ranges_mm = l.ranges_mm;
  return line;
}

int BagHead::frame_count() const { return static_cast<int>(impl_->frames.size()); }
int BagHead::line_count() const { return static_cast<int>(impl_->lines.size()); }
int BagHead::sweep_count() const { return static_cast<int>(impl_->clouds.size()); }
int BagHead::sweep_lines() const {
  return static_cast<int>(std::count_if(impl_->lines.begin(), impl_->lines.end(),
                                        [](const ReplayLine& l) { return l.sweep == 0; }));
}
head::Duration BagHead::duration() const { return head::Duration(impl_->last - impl_->origin); }
double BagHead::origin_stamp_s() const { return impl_->origin * 1e-9; }
int BagHead::commands_ignored() const { return impl_->commands; }

}  // namespace osr::ros
