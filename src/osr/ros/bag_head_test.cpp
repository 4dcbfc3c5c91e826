// BagHead against what the simulated head produced while `record_bag` wrote the bag: the same
// frames, lines, angles and stamps back in the same order; a tilt sweep on the replay is the
// recorded cloud and measures the same; commands move nothing; bad bags are one InputError.

#include "osr/ros/bag_head.hpp"

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>

#include <filesystem>
#include <fstream>
#include <variant>

#include "osr/io/config_error.hpp"
#include "osr/io/head_config.hpp"
#include "osr/lrf/tilt_assembly.hpp"
#include "osr/ros/bag_reader.hpp"
#include "osr/ros/bag_record.hpp"
#include "osr/ros/observed_head.hpp"
#include "osr/ros/ros_test_util.hpp"

namespace osr::ros {
namespace {

namespace fs = std::filesystem;

// What the head produced, in the order it produced it.
struct ProducedMove {
  double time_s;
};
using Produced = std::variant<lrf::RawScanLine, head::StereoFrame, ProducedMove>;

class ProductionLog : public HeadObserver {
 public:
  void on_scan(const lrf::RawScanLine& line) override { items.emplace_back(line); }
  void on_frame(const head::StereoFrame& frame) override {
    head::StereoFrame copy = frame;
    copy.left = frame.left.clone();
    copy.right = frame.right.clone();
    items.emplace_back(copy);
  }
  void on_angles(const geometry::MotorAngles&, head::Duration time) override {
    items.emplace_back(ProducedMove{head::to_seconds(time)});
  }
  std::vector<Produced> items;
};

class BagHeadTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::make_test_dir(); }
  void TearDown() override { fs::remove_all(dir_); }

  // Records `sweeps` sweeps of 12 lines from the simulated street, logging what the head made.
  std::string record(int sweeps, ProductionLog* log = nullptr) {
    auto sim = testing::small_simulated_head(3);
    ProductionLog unused;
    ObservedHead observed(*sim, log ? *log : unused);
    StreamOptions o;
    o.sweep.lines = 12;
    o.frame_every_lines = 3;
    o.duration_s = sweeps == 1 ? 1.0 : 6.0;  // a sweep takes about 5 s of head time
    const std::string path = (dir_ / "street.bag").string();
    const RecordReport r = record_bag(observed, path, o);
    EXPECT_EQ(r.counts.clouds, sweeps) << r.head_seconds;
    return path;
  }
  fs::path dir_;
};

double angle_error(const geometry::MotorAngles& a, double alpha, double beta, double gamma) {
  return std::max({std::abs(a.alpha - alpha), std::abs(a.beta - beta), std::abs(a.gamma - gamma)});
}

TEST_F(BagHeadTest, ReplaysTheRecordedFramesLinesAnglesAndStampsInOrder) {
  ProductionLog log;
  const std::string path = record(1, &log);
  BagHead bag(path, testing::small_head());
  const UrgParameters urg;
  ASSERT_TRUE(std::holds_alternative<ProducedMove>(log.items.front()));
  const double origin = std::get<ProducedMove>(log.items.front()).time_s;  // the first message
  int frames = 0, lines = 0;
  for (const Produced& item : log.items) {
    if (const auto* f = std::get_if<head::StereoFrame>(&item)) {
      const head::StereoFrame r = bag.grab_stereo();
      EXPECT_EQ(cv::norm(r.left, f->left, cv::NORM_INF), 0.0);
      EXPECT_EQ(cv::norm(r.right, f->right, cv::NORM_INF), 0.0);
      EXPECT_NEAR(head::to_seconds(r.time), head::to_seconds(f->time) - origin, 2e-9);
      EXPECT_LT(angle_error(r.angles, f->angles.alpha, f->angles.beta, f->angles.gamma), 1e-9);
      EXPECT_EQ(bag.now(), r.time);
      ++frames;
    } else if (const auto* l = std::get_if<lrf::RawScanLine>(&item)) {
      const lrf::RawScanLine r = bag.scan();
      EXPECT_NEAR(r.time_s, l->time_s - origin, 2e-9);
      EXPECT_LT(angle_error({r.pan, r.tilt_start, r.roll}, l->pan, l->tilt_start, l->roll), 1e-9);
      ASSERT_EQ(r.ranges_mm.size(), l->ranges_mm.size());
      for (std::size_t i = 0; i < r.ranges_mm.size(); ++i) {
        const std::uint16_t mm = l->ranges_mm[i];
        const bool measured = mm >= urg.min_range_mm && mm <= urg.max_range_mm;
        EXPECT_EQ(r.ranges_mm[i], measured ? mm : 0) << "line " << lines << " step " << i;
      }
      ++lines;
    }
  }
  EXPECT_EQ(frames, bag.frame_count());
  EXPECT_EQ(lines, bag.line_count());
  EXPECT_EQ(lines, 12);
  EXPECT_EQ(bag.sweep_count(), 1);
  EXPECT_EQ(bag.sweep_lines(), 12);
  EXPECT_THROW(bag.scan(), RecordingEnded);
  EXPECT_THROW(bag.grab_stereo(), RecordingEnded);
}

TEST_F(BagHeadTest, ATiltSweepOnTheReplayIsTheRecordedCloudAndMeasuresTheSame) {
  const std::string path = record(2);
  const std::vector<BagCloud> recorded = read_bag_clouds(path);
  ASSERT_EQ(recorded.size(), 2u);
  BagHead bag(path, testing::small_head());
  ASSERT_EQ(bag.sweep_lines(), 12);
  // The pipeline's pattern: frames first (the sweep's own are passed), then a sweep elsewhere.
  bag.grab_stereo();
  bag.grab_stereo();
  const geometry::MotorAngles before = bag.angles();
  ASSERT_TRUE(bag.move_to({0.7, 0.1, 0.0}).has_value());
  EXPECT_EQ(bag.move_to({0.0, 9.0, 0.0}), std::nullopt);  // beyond the tilt motor's limits
  EXPECT_EQ(bag.commands_ignored(), 2);
  EXPECT_LT(angle_error(bag.angles(), before.alpha, before.beta, before.gamma), 1e-12);
  const lrf::RawTiltScan raw = head::tilt_scan(bag, {0.1, 0.5, 12});  // asks for another sweep
  const PointGrid grid = lrf::assemble_tilt_scan(raw, bag.geometry().kinematics, bag.urg());
  // A sweep that began mid-recording starts at the next sweep's first line: the second cloud.
  const PointGrid& direct = recorded[1].grid;
  ASSERT_EQ(grid.width, direct.width);
  ASSERT_EQ(grid.height, direct.height);
  int compared = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    ASSERT_EQ(grid.points[i].allFinite(), direct.points[i].allFinite()) << i;
    if (!grid.points[i].allFinite()) continue;
    EXPECT_LT((grid.points[i] - direct.points[i]).norm(), 1e-5f) << i;
    ++compared;
  }
  EXPECT_GT(compared, static_cast<int>(grid.size()) / 2);
  const cloud::ScanMeasurement m = cloud::measure_scan(grid, cloud::ScanMeasurementOptions{});
  const cloud::ScanMeasurement d = cloud::measure_scan(direct, cloud::ScanMeasurementOptions{});
  ASSERT_EQ(m.objects.size(), d.objects.size());
  for (std::size_t k = 0; k < m.objects.size(); ++k) {
    EXPECT_LT((m.objects[k].posture.center - d.objects[k].posture.center).norm(), 1e-4);
    EXPECT_NEAR(m.objects[k].posture.radius, d.objects[k].posture.radius, 1e-4);
  }
  EXPECT_EQ(m.labels, d.labels);
  EXPECT_THROW(head::tilt_scan(bag, {0.0, 0.6, 12}), RecordingEnded);
}

TEST_F(BagHeadTest, NotABagAMissingTopicAndAnotherHeadAreOneInputError) {
  const std::string junk = (dir_ / "junk.bag").string();
  std::ofstream(junk) << "this is not a bag\n";
  EXPECT_THROW(BagHead(junk, testing::small_head()), io::InputError);
  EXPECT_THROW(BagHead((dir_ / "absent.bag").string(), testing::small_head()), io::InputError);

  const std::string scans_only = (dir_ / "scans.bag").string();
  {
    rosbag::Bag b(scans_only, rosbag::bagmode::Write);
    sensor_msgs::LaserScan s;
    s.header.stamp = ::ros::Time(100, 0);
    s.ranges.assign(682, 1.0f);
    s.angle_min = static_cast<float>(UrgParameters{}.step_angle(44));
    b.write("/osr/scan", s.header.stamp, s);
  }
  try {
    BagHead head(scans_only, testing::small_head());
    ADD_FAILURE() << "a bag without /tf replayed";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/tf"), std::string::npos) << e.what();
  }
  const std::string path = record(1);
  try {
    BagHead head(path, io::default_head_geometry());  // 640×480, the bag has 160×120
    ADD_FAILURE() << "a bag of another head replayed";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("camera_info"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace osr::ros
