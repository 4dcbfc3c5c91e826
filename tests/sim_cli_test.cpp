// osr sim on the command line: outputs, determinism, and bad options.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_test_util.hpp"

namespace {

namespace fs = std::filesystem;
using osr::testing::run_osr;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / name;
  fs::remove_all(d);
  return d;
}

TEST(SimCliTest, SceneWritesEveryFileAndTruthInTheIssuesFormat) {
  const fs::path d = fresh_dir("osr_sim_scene");
  const auto r = run_osr("sim scene --seed 3 --lines 12 --json --out " + d.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"left.png", "right.png", "scan.pcd", "scan_raw.txt", "truth.json", "quicklook.png"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  const auto truth = nlohmann::json::parse(slurp(d / "truth.json"));
  EXPECT_TRUE(truth.contains("head"));
  EXPECT_NEAR(truth["floor"]["normal"][2].get<double>(), 1.0, 1e-12);
  ASSERT_FALSE(truth["objects"].empty());
  for (const auto& o : truth["objects"]) {
    for (const char* k : {"kind", "class", "center", "axis", "center_world", "axis_world", "radius",
                          "length", "pose", "box_left", "box_right"})
      EXPECT_TRUE(o.contains(k)) << k;
    EXPECT_TRUE(o["class"] == "bottle" || o["class"] == "can");
    EXPECT_TRUE(o["pose"] == "lying" || o["pose"] == "standing");
  }
  const std::string pcd = slurp(d / "scan.pcd");
  EXPECT_NE(pcd.find("WIDTH 682"), std::string::npos);
  EXPECT_NE(pcd.find("HEIGHT 12"), std::string::npos);
  EXPECT_NE(pcd.find("label"), std::string::npos);
}

TEST(SimCliTest, SameSeedSameBytes) {
  const fs::path a = fresh_dir("osr_sim_a"), b = fresh_dir("osr_sim_b"), c = fresh_dir("osr_sim_c");
  ASSERT_EQ(run_osr("sim scene --seed 5 --lines 6 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run_osr("sim scene --seed 5 --lines 6 --out " + b.string()).exit_code, 0);
  ASSERT_EQ(run_osr("sim scene --seed 6 --lines 6 --out " + c.string()).exit_code, 0);
  for (const char* f : {"left.png", "right.png", "scan.pcd", "scan_raw.txt", "truth.json"}) {
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
    EXPECT_NE(slurp(a / f), slurp(c / f)) << f;
  }
}

TEST(SimCliTest, ExistingFilesAreKeptWithoutForce) {
  const fs::path d = fresh_dir("osr_sim_force");
  ASSERT_EQ(run_osr("sim scene --lines 4 --out " + d.string()).exit_code, 0);
  const std::string before = slurp(d / "truth.json");
  const auto again = run_osr("sim scene --seed 9 --lines 4 --out " + d.string());
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(d / "truth.json"), before);
  EXPECT_EQ(run_osr("sim scene --seed 9 --lines 4 --force --out " + d.string()).exit_code, 0);
  EXPECT_NE(slurp(d / "truth.json"), before);
}

TEST(SimCliTest, BadOptionsGiveOneLineAndExitOne) {
  const fs::path d = fresh_dir("osr_sim_bad");
  auto one_line = [](const std::string& err) {
    return !err.empty() && err.find('\n') == err.size() - 1;
  };
  auto r = run_osr("sim scene --scene moon --out " + d.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_NE(r.err.find("unknown scene"), std::string::npos);
  r = run_osr("sim scene --out /proc/osr_cannot_write_here");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  r = run_osr("sim sequence --frames -3 --out " + d.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  r = run_osr("sim scene --lines -2 --out " + d.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(one_line(r.err)) << r.err;
  EXPECT_EQ(run_osr("sim scene").exit_code, 2);  // --out is required: usage error
}

TEST(SimCliTest, SequenceWritesFramesAndTruth) {
  const fs::path d = fresh_dir("osr_sim_seq");
  ASSERT_EQ(run_osr("sim sequence --frames 3 --out " + d.string()).exit_code, 0);
  EXPECT_TRUE(fs::exists(d / "left_0002.png"));
  EXPECT_TRUE(fs::exists(d / "right_0002.png"));
  const auto seq = nlohmann::json::parse(slurp(d / "sequence.json"));
  ASSERT_EQ(seq["frames"].size(), 3u);
  EXPECT_TRUE(seq["frames"][0].contains("objects"));
  EXPECT_TRUE(seq["frames"][0].contains("pedestrians"));
}

}  // namespace
