// The command-line contract of osr train / detect / eval detect (issue 5): exit codes, one-line
// errors, JSON keys, and a bottle found where it was put.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "cli_test_util.hpp"
#include "osr/synthetic/synthetic_bottles.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr {
namespace {

namespace fs = std::filesystem;

// ctest runs each test in its own process, in parallel: every process gets its own folder and
// its own stderr file (run_osr's shared one would be overwritten by a neighbour).
std::string process_dir() {
  return ::testing::TempDir() + "osr_cli_vision_" + std::to_string(getpid());
}

testing::RunResult run_osr(const std::string& args) {
  const std::string err_file = process_dir() + "/stderr.txt";
  testing::RunResult r;
  FILE* pipe = popen((std::string(OSR_PROGRAM) + " " + args + " 2>" + err_file).c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream f(err_file);
  r.err.assign((std::istreambuf_iterator<char>(f)), {});
  return r;
}

class CliVisionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = process_dir();
    fs::remove_all(dir_);
    fs::create_directories(dir_ + "/templates");
    const auto set = synthetic::synthetic_template_set(2, 12);
    for (size_t i = 0; i < set.size(); ++i)
      cv::imwrite(dir_ + "/templates/t" + std::to_string(100 + i) + ".png", set[i]);
    std::mt19937_64 rng(3);
    cv::Mat frame = synthetic::synthetic_ground({640, 480}, rng);
    synthetic::paste_template(frame, set[5], {300, 330}, 1.0, true);  // near the bottom centre
    synthetic::paste_template(frame, set[14], {20, 20}, 1.0, true);
    cv::imwrite(dir_ + "/frame.png", frame);
    const auto r = run_osr("train --templates " + dir_ + "/templates --out " + dir_ +
                           "/model.osr --k 12 --montage " + dir_ + "/montage.png --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    train_json_ = r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string dir_;
  static std::string train_json_;
};
std::string CliVisionTest::dir_;
std::string CliVisionTest::train_json_;

TEST_F(CliVisionTest, TrainReportsProportionsAndTheSelfScoreCheck) {
  const auto j = nlohmann::json::parse(train_json_);
  EXPECT_EQ(j["templates"], 24);
  EXPECT_EQ(j["k"], 12);
  EXPECT_EQ(j["normalisation"], "zero_mean_unit_norm");
  EXPECT_EQ(j["cumulative_d"].size(), j["rank"].get<size_t>());
  EXPECT_GE(j["self_score"]["with_u0"]["min"].get<double>(),
            j["self_score"]["without_u0"]["min"].get<double>());
  EXPECT_TRUE(fs::exists(dir_ + "/montage.png"));
}

TEST_F(CliVisionTest, DetectFindsBothBottlesAndTargetsTheLowerOne) {
  const auto r = run_osr("detect --model " + dir_ + "/model.osr --image " + dir_ +
                         "/frame.png --json --out " + dir_ + "/annotated.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_GE(j["detections"].size(), 2u);
  ASSERT_FALSE(j["target"].is_null());
  const auto& t = j["detections"][j["target"].get<size_t>()];
  EXPECT_NEAR(t["window"][0].get<double>(), 300, 2);
  EXPECT_NEAR(t["window"][1].get<double>(), 330, 2);
  // The box is the bottle inside the window (the nearest template's object box).
  EXPECT_GE(t["box"][0].get<double>(), 300 - 2);
  EXPECT_LT(t["box"][2].get<double>(), t["window"][2].get<double>());
  EXPECT_GE(t["template"].get<int>(), 0);
  EXPECT_GE(t["score"].get<double>(), 0.9);
  EXPECT_TRUE(j.contains("ms"));
  EXPECT_TRUE(j.contains("peak_memory_mib"));
  EXPECT_TRUE(fs::exists(dir_ + "/annotated.png"));
}

TEST_F(CliVisionTest, BadInputsGiveOneLineAndExitOne) {
  // Truncated model.
  {
    std::ifstream in(dir_ + "/model.osr", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(dir_ + "/short.osr", std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  }
  for (const std::string& args :
       {"detect --model " + dir_ + "/short.osr --image " + dir_ + "/frame.png",
        "detect --model " + dir_ + "/frame.png --image " + dir_ + "/frame.png",
        "detect --model " + dir_ + "/model.osr --image " + dir_ + "/model.osr",
        "detect --model " + dir_ + "/missing.osr --image " + dir_ + "/frame.png",
        "train --templates " + dir_ + "/empty --out " + dir_ + "/x.osr",
        "eval detect --scenes 2 --model " + dir_ + "/short.osr"}) {
    if (args.find("/empty") != std::string::npos) fs::create_directories(dir_ + "/empty");
    const auto r = run_osr(args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ + "/x.osr"));
  // A non-image file among the templates is named.
  fs::create_directories(dir_ + "/bad_templates");
  std::ofstream(dir_ + "/bad_templates/a.png") << "not a png";
  const auto r = run_osr("train --templates " + dir_ + "/bad_templates --out " + dir_ + "/y.osr");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("a.png"), std::string::npos) << r.err;
}

TEST_F(CliVisionTest, BadCascadeModelsGiveOneLineAndExitOne) {
  // A cascade magic with a truncated header, one with a body that does not match its length,
  // and an eigenspace model where a cascade model is asked for.
  std::ofstream(dir_ + "/trunc_cascade.osr", std::ios::binary) << "OSRCASCD\x01\x00";
  std::ofstream(dir_ + "/bad_cascade.osr", std::ios::binary)
      << std::string("OSRCASCD\x01\x00\x00\x00\x05\x00\x00\x00\x00\x00\x00\x00", 20)
      << "{}garbage-that-is-longer-than-five";
  for (const std::string& args :
       {"detect --model " + dir_ + "/trunc_cascade.osr --image " + dir_ + "/frame.png",
        "detect --model " + dir_ + "/bad_cascade.osr --image " + dir_ + "/frame.png",
        "eval detect --scenes 1 --model " + dir_ + "/bad_cascade.osr",
        "eval detect --scenes 1 --method cascade --model " + dir_ + "/model.osr"}) {
    const auto r = run_osr(args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  const auto wrong =
      run_osr("eval detect --scenes 1 --method cascade --model " + dir_ + "/model.osr");
  EXPECT_NE(wrong.err.find("eigenspace"), std::string::npos) << wrong.err;
}

TEST_F(CliVisionTest, UsageErrorsExitTwo) {
  EXPECT_EQ(run_osr("train --out x.osr").exit_code, 2);  // no template source
  EXPECT_EQ(run_osr("train --synthetic --templates d --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("detect --model m").exit_code, 2);
  EXPECT_EQ(run_osr("detect --model m --image i --threshold 2").exit_code, 2);
  EXPECT_EQ(run_osr("train --synthetic --out x.osr --k 5 --cumulative 0.5").exit_code, 2);
  // The verifier's classifier is one of those OpenCV ml offers here.
  EXPECT_EQ(run_osr("train --method cascade --classifier boost --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("train --method cascade --classifier svm --svm-c -1 --out x.osr").exit_code, 2);
  // The fusion's options need --fuse, and in range.
  EXPECT_EQ(run_osr("eval detect --scenes 1 --fusion-match-iou 0.5").exit_code, 2);
  EXPECT_EQ(run_osr("eval detect --scenes 1 --fuse --fusion-keep-unconfirmed 2").exit_code, 2);
  // The box refiner's options.
  EXPECT_EQ(run_osr("eval detect --scenes 1 --refine-from 2").exit_code, 2);
  EXPECT_EQ(run_osr("train --method cascade --refine maybe --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("train --method cascade --refine-from 1.5 --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("train --method cascade --ridge 0 --out x.osr").exit_code, 2);
  // The street's wear is a share.
  EXPECT_EQ(run_osr("eval detect --scenes 1 --worn 1.5").exit_code, 2);
  EXPECT_EQ(run_osr("train --method cascade --worn -0.2 --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("eval detect --scenes 1 --texture-gain -1").exit_code, 2);
  // The CNN's blend lies in [0, 1].
  EXPECT_EQ(run_osr("train --method cascade --cnn-gate 1.5 --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("train --method cascade --cnn-epochs 0 --out x.osr").exit_code, 2);
  EXPECT_EQ(run_osr("eval detect --scenes 1 --cnn-weight -0.1").exit_code, 2);
}

TEST_F(CliVisionTest, EvalOnAnnotatedPhotosPrintsPrecisionAndRecall) {
  // Two annotated photos; a given model is scored on both (nothing to train).
  const std::string voc = dir_ + "/voc";
  fs::create_directories(voc);
  std::mt19937_64 rng(8);
  const auto set = synthetic::synthetic_template_set(2, 12);
  // The annotation is the bottle itself: the template's object box, halved, at (60, 40).
  const cv::Rect2f object = vision::template_object_box(set[3], set[3].cols, set[3].rows);
  const int x0 = 60 + cvRound(object.x / 2), y0 = 40 + cvRound(object.y / 2);
  const int x1 = x0 + cvRound(object.width / 2), y1 = y0 + cvRound(object.height / 2);
  for (const char* name : {"a", "b"}) {
    cv::Mat photo = synthetic::synthetic_ground({320, 240}, rng);
    synthetic::paste_template(photo, set[3], {60, 40}, 0.5, true);  // 75×55 at (60, 40)
    cv::imwrite(voc + "/" + std::string(name) + ".png", photo);
    std::ofstream(voc + "/" + std::string(name) + ".xml")
        << "<annotation><filename>" << name << ".png</filename><size><width>320</width>"
        << "<height>240</height></size><object><name>bottle</name><bndbox><xmin>" << x0
        << "</xmin><xmax>" << x1 << "</xmax><ymin>" << y0 << "</ymin><ymax>" << y1
        << "</ymax></bndbox></object></annotation>";
  }
  const auto r = run_osr("eval detect --voc " + voc + " --model " + dir_ + "/model.osr --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["protocol"], "all_photos");
  EXPECT_EQ(j["photos_in_folder"], 2);
  EXPECT_EQ(j["test_photos"], 2);
  EXPECT_EQ(j["test_boxes"], 2);
  EXPECT_EQ(j["scored_photos"], nlohmann::json({"a.png", "b.png"}));
  EXPECT_DOUBLE_EQ(j["recall"].get<double>(), 1.0);
  EXPECT_GT(j["precision"].get<double>(), 0.0);
  EXPECT_TRUE(j["models"].contains("given_model"));
}

TEST_F(CliVisionTest, TrainFromPhotosMakesACascadeThatEvalScores) {
  // Two photos, one bright bottle-like blob each: train --from-voc makes a cascade by default
  // (--method eigenspace the chapter's model), and eval detect --voc recognises it.
  const std::string voc = dir_ + "/voc_cascade";
  fs::create_directories(voc);
  for (const char* name : {"a", "b"}) {
    cv::Mat photo(160, 160, CV_8UC3, cv::Scalar(60, 80, 100));
    const cv::Rect box(name[0] == 'a' ? 30 : 70, 50, 70, 30);
    cv::rectangle(photo, box, cv::Scalar(235, 230, 225), cv::FILLED);
    cv::rectangle(photo, cv::Rect(box.x, box.y + 8, 10, 14), cv::Scalar(0, 120, 255), cv::FILLED);
    cv::Mat noise(photo.size(), CV_8UC3);
    cv::randn(noise, cv::Scalar(0, 0, 0), cv::Scalar(10, 10, 10));
    photo += noise;
    cv::imwrite(voc + "/" + std::string(name) + ".png", photo);
    std::ofstream(voc + "/" + std::string(name) + ".xml")
        << "<annotation><filename>" << name << ".png</filename><size><width>160</width>"
        << "<height>160</height></size><object><name>bottle</name><bndbox><xmin>" << box.x
        << "</xmin><xmax>" << box.x + box.width << "</xmax><ymin>" << box.y << "</ymin><ymax>"
        << box.y + box.height << "</ymax></bndbox></object></annotation>";
  }
  const std::string model = dir_ + "/photos.osr";
  const auto t = run_osr("train --from-voc " + voc + " --out " + model +
                         " --trees 10 --max-depth 6 --variants 2 --crop-size 16 --mined 0 --json");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(nlohmann::json::parse(t.out)["method"], "cascade");
  const auto r = run_osr("eval detect --voc " + voc + " --model " + model + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["protocol"], "all_photos");
  EXPECT_EQ(j["test_boxes"], 2);
  EXPECT_EQ(j["models"]["given_model"]["method"], "cascade");
  EXPECT_EQ(j["models"]["given_model"]["true_positives"].get<int>() +
                j["models"]["given_model"]["false_negatives"].get<int>(),
            2);
  // The eigenspace model from the same photos, as before.
  const auto e =
      run_osr("train --from-voc " + voc + " --method eigenspace --k 3 --size 24,16 --out " + dir_ +
              "/photos_eigen.osr --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(nlohmann::json::parse(e.out)["k"], 3);
  // A corrupt or truncated cascade model where the photos are scored: one line, exit 1.
  std::string bytes;
  {
    std::ifstream f(model, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  std::ofstream(dir_ + "/photos_trunc.osr", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  bytes[bytes.size() / 2] ^= 0x5a;
  std::ofstream(dir_ + "/photos_flip.osr", std::ios::binary) << bytes;
  for (const char* bad : {"/photos_trunc.osr", "/photos_flip.osr"}) {
    const auto b = run_osr("eval detect --voc " + voc + " --model " + dir_ + bad);
    EXPECT_EQ(b.exit_code, 1) << bad;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << bad << ": " << b.err;
  }
  // A cascade asked of an eigenspace model.
  const auto w = run_osr("eval detect --voc " + voc + " --method cascade --model " + dir_ +
                         "/photos_eigen.osr");
  EXPECT_EQ(w.exit_code, 1);
  EXPECT_NE(w.err.find("eigenspace"), std::string::npos) << w.err;
  // The montage refuses to overwrite without --force.
  std::ofstream(dir_ + "/montage.png") << "x";
  EXPECT_EQ(run_osr("eval detect --voc " + voc + " --montage " + dir_ + "/montage.png").exit_code,
            1);
}

TEST_F(CliVisionTest, EvalOnSimulatedScenesSplitsByLighting) {
  // Seed 1 is sunny, seed 2 overcast; every bottle to find is found or missed, once. (The
  // suite's small model keeps this quick; the default trains on the simulator's templates.)
  const auto r = run_osr("eval detect --scenes 2 --json --model " + dir_ + "/model.osr");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["by_lighting"].contains("sunny"));
  ASSERT_TRUE(j["by_lighting"].contains("overcast"));
  int to_find = 0;
  for (const char* light : {"sunny", "overcast"}) {
    const auto& e = j["by_lighting"][light];
    EXPECT_EQ(e["scenes"], 1);
    EXPECT_EQ(e["true_positives"].get<int>() + e["false_negatives"].get<int>(),
              e["bottles_to_find"].get<int>());
    to_find += e["bottles_to_find"].get<int>();
  }
  EXPECT_GT(to_find, 0);
  EXPECT_EQ(j["bottles_to_find"], to_find);
  EXPECT_EQ(j["by_lighting"]["all"]["sweep"].size(), 7u);
  // --scenes and --voc are one or the other.
  EXPECT_EQ(run_osr("eval detect --scenes 2 --voc " + dir_).exit_code, 2);
}

TEST_F(CliVisionTest, TrainTakesObjectBoxesFromTemplatesJson) {
  // Templates on a floor (gray 60, as `osr sim templates --ground` keeps it): brightness cannot
  // tell the bottle, templates.json's object_box does.
  const std::string d = dir_ + "/floor_templates";
  fs::create_directories(d);
  const auto set = synthetic::synthetic_template_set(1, 12);
  nlohmann::json index = {{"templates", nlohmann::json::array()}};
  std::vector<cv::Rect> boxes;
  for (size_t i = 0; i < set.size(); ++i) {
    const std::string name = std::to_string(100 + i) + ".png";
    cv::imwrite(d + "/" + name, set[i] + cv::Scalar(60));
    boxes.push_back(cv::boundingRect(set[i] > 8));
    const cv::Rect& b = boxes.back();
    index["templates"].push_back({{"file", name}, {"object_box", {b.x, b.y, b.width, b.height}}});
  }
  std::ofstream(d + "/templates.json") << index.dump();
  cv::Mat frame(480, 640, CV_8UC1, cv::Scalar(60));
  cv::Mat(set[3] + cv::Scalar(60)).copyTo(frame(cv::Rect(300, 330, 150, 110)));
  cv::imwrite(dir_ + "/floor_frame.png", frame);
  ASSERT_EQ(run_osr("train --templates " + d + " --out " + d + "/m.osr --k 8").exit_code, 0);
  const auto r = run_osr("detect --single-scale --json --model " + d + "/m.osr --image " + dir_ +
                         "/floor_frame.png");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["target"].is_null());
  const auto& t = j["detections"][j["target"].get<size_t>()];
  const int l = t["template"].get<int>();
  ASSERT_GE(l, 0);
  const cv::Rect& b = boxes[static_cast<size_t>(l)];
  EXPECT_NEAR(t["box"][0].get<double>(), t["window"][0].get<double>() + b.x, 1.0);
  EXPECT_NEAR(t["box"][1].get<double>(), t["window"][1].get<double>() + b.y, 1.0);
  EXPECT_NEAR(t["box"][2].get<double>(), b.width, 1.0);
  EXPECT_NEAR(t["box"][3].get<double>(), b.height, 1.0);
  // Several folders train together (the floor set beside the suite's black-background one).
  const auto both = run_osr("train --templates " + d + " --templates " + dir_ +
                            "/templates --out " + d + "/both.osr --k 8 --json");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_EQ(nlohmann::json::parse(both.out)["templates"], 12 + 24);
  // A malformed box is named, and nothing is written.
  index["templates"][0]["object_box"] = {1, 2, 3};
  std::ofstream(d + "/templates.json") << index.dump();
  const auto bad = run_osr("train --templates " + d + " --out " + d + "/bad.osr");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("templates.json: key 'templates[0].object_box'"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(d + "/bad.osr"));
  // A box far outside its template is refused, not replaced by the whole window (issue 18).
  index["templates"][1]["object_box"] = {1, 2, 3, 4};
  index["templates"][0]["object_box"] = {500, 2, 30, 40};
  std::ofstream(d + "/templates.json") << index.dump();
  const auto outside = run_osr("train --templates " + d + " --out " + d + "/bad.osr");
  EXPECT_EQ(outside.exit_code, 1);
  EXPECT_NE(outside.err.find("key 'templates[0].object_box': box lies outside 100.png"),
            std::string::npos)
      << outside.err;
  EXPECT_FALSE(fs::exists(d + "/bad.osr"));
}

// Issue 18: outputs are checked before anything is written; nothing is replaced without
// --force.
TEST_F(CliVisionTest, TrainReplacesNothingWithoutForceAndChecksEveryOutputFirst) {
  const std::string model = dir_ + "/force.osr";
  const std::string train = "train --templates " + dir_ + "/templates --k 4 --out " + model;
  fs::remove(model);
  ASSERT_EQ(run_osr(train).exit_code, 0);
  const auto size = fs::file_size(model);
  std::ofstream(model, std::ios::app) << "x";  // marks the old file
  const auto again = run_osr(train);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err,
            "osr: " + model + ": key '--out': already exists; pass --force to replace it\n");
  EXPECT_EQ(fs::file_size(model), size + 1);
  ASSERT_EQ(run_osr(train + " --force").exit_code, 0);
  EXPECT_EQ(fs::file_size(model), size);
  // A montage into a missing folder fails before the model is written.
  fs::remove(model);
  const auto montage = run_osr(train + " --montage " + dir_ + "/no/such/dir/m.png");
  EXPECT_EQ(montage.exit_code, 1);
  EXPECT_NE(montage.err.find("key '--montage': folder " + dir_ + "/no/such/dir does not exist"),
            std::string::npos)
      << montage.err;
  EXPECT_FALSE(fs::exists(model));
}

}  // namespace
}  // namespace osr
