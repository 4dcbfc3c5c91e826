#include "osr/head/stereo_camera.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

namespace osr::head {
namespace {

// A camera whose frame k is a grey level k (so consecutive frames differ), with a frozen
// stretch, drop-outs and an end on demand. Re-opening restarts it.
class FakeCamera final : public Camera {
 public:
  int freeze_from = -1;  // frames from here on repeat this one…
  int freeze_opens = 1;  // …during the first this-many opens
  int drop_at = -1;      // grab k fails (during the first open)
  int length = 1000;     // a recording of this many frames
  bool recording = false;
  int opens = 0;

  bool open(std::string*) override {
    ++opens;
    next_ = 0;
    return true;
  }
  bool grab() override {
    if (opens == 1 && next_ == drop_at) return false;
    if (next_ >= length) return false;
    ++next_;
    return true;
  }
  bool retrieve(cv::Mat& bgr) override {
    int k = next_ - 1;
    if (freeze_from >= 0 && opens <= freeze_opens && k > freeze_from) k = freeze_from;
    bgr = cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(k % 256));
    return true;
  }
  bool is_recording() const override { return recording; }
  std::string name() const override { return "fake"; }

 private:
  int next_ = 0;
};

struct Pair {
  FakeCamera *left, *right;
  std::unique_ptr<StereoCamera> camera;
  std::vector<FaultReport> faults;
};

std::unique_ptr<Pair> make_pair(const std::function<void(FakeCamera&, FakeCamera&)>& script,
                                StereoCameraOptions o = {}) {
  auto p = std::make_unique<Pair>();
  auto l = std::make_unique<FakeCamera>(), r = std::make_unique<FakeCamera>();
  script(*l, *r);
  p->left = l.get();
  p->right = r.get();
  p->camera = std::make_unique<StereoCamera>(std::move(l), std::move(r), o);
  p->camera->set_fault_handler([q = p.get()](const FaultReport& f) { q->faults.push_back(f); });
  return p;
}

TEST(StereoCamera, FrozenCameraIsReportedAndThePairReopened) {
  StereoCameraOptions o;
  o.frozen_frames = 3;
  auto p = make_pair([](FakeCamera&, FakeCamera& r) { r.freeze_from = 1; }, o);
  // Right frames 0, 1, 1, 1: the third identical one is the freeze.
  for (int k = 0; k < 3; ++k) p->camera->grab();
  EXPECT_TRUE(p->faults.empty());
  const StereoGrab g = p->camera->grab();
  ASSERT_EQ(p->faults.size(), 1u);
  EXPECT_NE(p->faults[0].detail.find("frozen (3 identical frames)"), std::string::npos);
  EXPECT_EQ(p->left->opens, 2);  // both re-opened, together
  EXPECT_EQ(p->right->opens, 2);
  EXPECT_EQ(g.left.at<cv::Vec3b>(0, 0)[0], 0);  // the first frame after the re-open
}

TEST(StereoCamera, DroppedCameraIsReopenedAndOneThatStaysFrozenIsAFault) {
  auto p = make_pair([](FakeCamera& l, FakeCamera&) { l.drop_at = 2; });
  p->camera->grab();
  p->camera->grab();
  p->camera->grab();
  ASSERT_EQ(p->faults.size(), 1u);
  EXPECT_NE(p->faults[0].detail.find("dropped"), std::string::npos);

  StereoCameraOptions o;
  o.frozen_frames = 2;
  o.max_reopens = 2;
  auto stuck = make_pair(
      [](FakeCamera&, FakeCamera& r) {
        r.freeze_from = 0;
        r.freeze_opens = 100;
      },
      o);
  // Each re-open gives one frame that cannot yet be a freeze; the next is frozen again.
  EXPECT_THROW(
      {
        for (int k = 0; k < 10; ++k) stuck->camera->grab();
      },
      HardwareFault);
  EXPECT_EQ(stuck->faults.size(), 2u);
}

TEST(StereoCamera, TheEndOfARecordingIsTheEndOfInput) {
  auto p = make_pair([](FakeCamera& l, FakeCamera& r) {
    l.recording = r.recording = true;
    l.length = r.length = 2;
  });
  p->camera->grab();
  p->camera->grab();
  EXPECT_THROW(p->camera->grab(), EndOfInput);
  EXPECT_TRUE(p->faults.empty());
}

TEST(VideoCamera, ReadsAFolderInNameOrderAndRefusesAnEmptyOne) {
  const auto dir = std::filesystem::temp_directory_path() / "osr_video_camera_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (int k : {2, 0, 1}) {
    char name[16];
    std::snprintf(name, sizeof name, "f%d.png", k);
    cv::imwrite((dir / name).string(), cv::Mat(3, 5, CV_8UC3, cv::Scalar::all(10 * k)));
  }
  std::filesystem::create_directories(dir / "empty");
  VideoCamera cam(dir.string());
  std::string why;
  ASSERT_TRUE(cam.open(&why)) << why;
  EXPECT_TRUE(cam.is_recording());
  cv::Mat frame;
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(cam.grab());
    ASSERT_TRUE(cam.retrieve(frame));
    EXPECT_EQ(frame.at<cv::Vec3b>(0, 0)[0], 10 * k);
  }
  EXPECT_FALSE(cam.grab());
  VideoCamera empty((dir / "empty").string());
  EXPECT_FALSE(empty.open(&why));
  EXPECT_NE(why.find("no image files"), std::string::npos);
  VideoCamera missing("/dev/video97");
  EXPECT_FALSE(missing.is_recording());
  EXPECT_FALSE(missing.open(&why));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace osr::head
