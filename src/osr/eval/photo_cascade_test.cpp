#include "osr/eval/photo_cascade.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "osr/eval/detect_photos.hpp"
#include "osr/io/cascade_model_file.hpp"

namespace osr::eval {
namespace {

namespace fs = std::filesystem;

// Four 96×96 "photos": mottled soil with one bright, orange-capped bottle each, annotated.
class PhotoCascadeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("osr_photo_cascade_" + std::to_string(getpid()))).string();
    fs::create_directories(dir_);
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<int> at(10, 40);
    for (int i = 0; i < 4; ++i) {
      cv::Mat photo(96, 96, CV_8UC3, cv::Scalar(60, 80, 100));
      cv::Mat noise(96, 96, CV_8UC3);
      cv::randn(noise, cv::Scalar(0, 0, 0), cv::Scalar(12, 12, 12));
      photo += noise;
      const cv::Rect box(at(rng), at(rng), 48, 22);
      cv::rectangle(photo, box, cv::Scalar(235, 230, 225), cv::FILLED);
      cv::rectangle(photo, cv::Rect(box.x, box.y + 6, 8, 10), cv::Scalar(0, 120, 255), cv::FILLED);
      const std::string name = "p" + std::to_string(i);
      cv::imwrite(dir_ + "/" + name + ".png", photo);
      std::ofstream(dir_ + "/" + name + ".xml")
          << "<annotation><filename>" << name << ".png</filename><size><width>96</width>"
          << "<height>96</height></size><object><name>bottle</name><bndbox><xmin>" << box.x
          << "</xmin><xmax>" << box.x + box.width << "</xmax><ymin>" << box.y << "</ymin><ymax>"
          << box.y + box.height << "</ymax></bndbox></object></annotation>";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  static PhotoCascadeOptions tiny() {
    PhotoCascadeOptions o;
    o.cascade.frame_width = 96;
    o.cascade.proposals.ground_windows = {32, 96};
    o.cascade.proposals.min_side = 6;
    o.verifier.trees = 8;
    o.verifier.max_depth = 6;
    o.verifier.crop_size = 16;
    o.variants = 2;
    o.box_copies = 1;
    o.negatives_per_photo = 10;
    return o;
  }
  std::string dir_;
};

TEST(Dihedral, BoxFollowsItsImage) {
  // A non-square image with one white box: each flip/turn moves the box where dihedral_box says.
  cv::Mat image(30, 50, CV_8UC1, cv::Scalar(0));
  const cv::Rect box(5, 3, 12, 7);
  image(box).setTo(255);
  for (int v = 0; v < 8; ++v) {
    const cv::Mat moved = dihedral_image(image, v);
    EXPECT_EQ(cv::boundingRect(moved), dihedral_box(box, image.size(), v)) << "variant " << v;
  }
}

TEST_F(PhotoCascadeTest, TrainsAndScoresOnPhotos) {
  const auto photos = io::read_voc_folder(dir_);
  const PhotoCascadeTraining t = train_cascade_on_photos(photos, tiny());
  EXPECT_TRUE(t.model.verifier.trained());
  EXPECT_GT(t.samples.at("bottle_lying"), 4 * 2);  // each box, jittered, per variant
  EXPECT_GT(t.samples.at("background"), 0);
  PhotoEvalOptions o;
  const PhotoDetectionReport r = evaluate_on_photos(dir_, t.model, "tiny", o);
  EXPECT_EQ(r.protocol, "all_photos");
  EXPECT_EQ(r.test_photos, 4u);
  EXPECT_EQ(r.test_boxes, 4u);
  ASSERT_EQ(r.models.size(), 1u);
  const ModelResult& m = r.models.front();
  ASSERT_TRUE(m.threshold && m.proposal_recall);
  EXPECT_GT(*m.proposal_recall, 0.0);  // the bright blob is proposed
  for (const auto& [th, c] : m.at) EXPECT_EQ(c.true_positives + c.false_negatives, 4) << th;
  // The photos it trained on: found at the lowest threshold.
  EXPECT_GT(m.at.begin()->second.true_positives, 0);
  const auto j = to_json(r);
  EXPECT_EQ(j["models"]["given_model"]["method"], "cascade");
  EXPECT_DOUBLE_EQ(j["threshold"].get<double>(), t.model.options.min_confidence);
  // The odd half alone.
  o.given_half = 1;
  EXPECT_EQ(evaluate_on_photos(dir_, t.model, "tiny", o).test_photos, 2u);
}

TEST_F(PhotoCascadeTest, PhotoModelFileRoundTrips) {
  const auto photos = io::read_voc_folder(dir_);
  const PhotoCascadeTraining t = train_cascade_on_photos(photos, tiny());
  const vision::LitterCascadeModel back =
      io::decode_cascade_model(io::encode_cascade_model(t.model), "m.osr");
  EXPECT_EQ(back.options.frame_width, 96);
  EXPECT_EQ(back.options.proposals.ground_windows, std::vector<int>({32, 96}));
  EXPECT_DOUBLE_EQ(back.options.proposals.max_side_fraction, 1.0);
  EXPECT_EQ(back.verifier.options().crop_size, 16);
  const cv::Mat photo = cv::imread(photos[0].image_path, cv::IMREAD_COLOR);
  const auto a = vision::score_proposals(photo, t.model.verifier, t.model.options);
  const auto b = vision::score_proposals(photo, back.verifier, back.options);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].box, b[i].box);
    EXPECT_DOUBLE_EQ(a[i].verdict.confidence, b[i].verdict.confidence);
  }
}

TEST(PhotoCascadeSelection, RelativeConfidenceDropsTheWeakerOnes) {
  // Three separate boxes at 0.9, 0.7 and 0.5: at 0.7 of the best, the 0.5 one goes.
  const std::vector<vision::ScoredBox> scored = {
      {{0, 0, 10, 10}, {vision::LitterKind::kBottleLying, 0.9}},
      {{50, 0, 10, 10}, {vision::LitterKind::kBottleLying, 0.7}},
      {{100, 0, 10, 10}, {vision::LitterKind::kBottleLying, 0.5}}};
  vision::CascadeOptions o;
  o.min_confidence = 0.1;
  EXPECT_EQ(vision::select_detections(scored, o).size(), 3u);
  o.relative_confidence = 0.7;
  const auto kept = vision::select_detections(scored, o);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_DOUBLE_EQ(kept[1].confidence, 0.7);
}

TEST_F(PhotoCascadeTest, FrameWidthScalesTheBoxesBack) {
  // A model at frame width 96 sees a photo shown at twice its size as it sees the photo: the
  // same proposals, at twice the coordinates.
  const auto photos = io::read_voc_folder(dir_);
  const PhotoCascadeTraining t = train_cascade_on_photos(photos, tiny());
  const cv::Mat photo = cv::imread(photos[1].image_path, cv::IMREAD_COLOR);
  cv::Mat big;
  cv::resize(photo, big, cv::Size(), 2, 2, cv::INTER_NEAREST);
  const auto small = vision::score_proposals(photo, t.model.verifier, t.model.options);
  const auto large = vision::score_proposals(big, t.model.verifier, t.model.options);
  ASSERT_EQ(small.size(), large.size());
  ASSERT_FALSE(small.empty());
  for (size_t i = 0; i < small.size(); ++i) {
    const cv::Rect& a = small[i].box;
    EXPECT_EQ(large[i].box, cv::Rect(2 * a.x, 2 * a.y, 2 * a.width, 2 * a.height) &
                                cv::Rect(0, 0, big.cols, big.rows));
  }
}

TEST(PhotoCascadeOptions, StreetModelsKeepTheFrameAsItIs) {
  // The street defaults have no frame resize, so their files need no new field.
  EXPECT_EQ(vision::CascadeOptions{}.frame_width, 0);
  EXPECT_EQ(photo_cascade_options().frame_width, 320);
  PhotoCascadeOptions bad;
  bad.variants = 9;
  EXPECT_FALSE(bad.validate().empty());
}

}  // namespace
}  // namespace osr::eval
