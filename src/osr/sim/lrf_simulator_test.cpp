#include "osr/sim/lrf_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "osr/sim/ray_cast.hpp"
#include "osr/sim/sim_test_util.hpp"
#include "osr/sim/simulated_head.hpp"

namespace osr::sim {
namespace {

constexpr double kOnSurfaceTolerance = 1e-3;  // m: the 1 mm (integer-mm rounding ≤ 0.5 mm)

SimulatedTiltScan scan_of(Scene scene, const UrgErrorModel& model, std::uint64_t seed = 1) {
  SimulatedHeadOptions o;
  o.urg_model = model;
  o.seed = seed;
  SimulatedHead head(std::move(scene), io::default_head_geometry(), {}, o);
  head::TiltSweep sweep;
  sweep.lines = 40;
  return simulate_tilt_scan(head, sweep);
}

TEST(LrfSimulatorTest, NoiseFreePointsLieOnTheSurfaceTheyAreLabelledWith) {
  const Scene scene = testing::still_scene(21);
  const SimulatedTiltScan scan = scan_of(scene, UrgErrorModel::noise_free());
  ASSERT_EQ(scan.grid.width, 682);
  ASSERT_EQ(scan.grid.height, 40);
  std::map<std::uint32_t, int> per_label;
  for (std::size_t i = 0; i < scan.grid.size(); ++i) {
    if (!scan.grid.points[i].allFinite()) continue;
    const std::uint32_t label = scan.grid.labels[i];
    ASSERT_NE(label, kLabelNone) << "noise-free points all have a surface";
    const Eigen::Vector3d p = scan.grid.points[i].cast<double>();  // Σr = Σw here
    ASSERT_LT(distance_to_label(scene, label, p), kOnSurfaceTolerance)
        << "point " << i << " label " << label;
    ++per_label[label];
  }
  EXPECT_GT(per_label[kLabelFloor], 5000);
  EXPECT_GT(per_label[kLabelWall], 100);
  EXPECT_GT(per_label[kLabelKerb], 20);
  EXPECT_GT(per_label[kLabelPedestrian], 20);
  int objects = 0;
  for (const auto& [label, n] : per_label) objects += label >= kLabelObjectBase ? 1 : 0;
  EXPECT_GE(objects, 3);
}

TEST(LrfSimulatorTest, RangeResidualsFollowTheErrorModel) {
  const Scene scene = testing::still_scene(22, Light::kOvercast);
  const UrgErrorModel model;
  const SimulatedTiltScan scan = scan_of(scene, model);
  double near_sum2 = 0, far_sum2 = 0, sum = 0;
  int near_n = 0, far_n = 0;
  for (std::size_t j = 0; j < scan.raw.lines.size(); ++j)
    for (std::size_t i = 0; i < scan.truth[j].size(); ++i) {
      const StepTruth& t = scan.truth[j][i];
      const int mm = scan.raw.lines[j].ranges_mm[i];
      if (mm < 20 || t.flags != 0) continue;  // plain returns only
      const double r = t.true_range_m;
      const double z = (mm / 1000.0 - r) / model.sigma(r);
      sum += z;
      (r < 1.0 ? near_sum2 : far_sum2) += z * z;
      ++(r < 1.0 ? near_n : far_n);
    }
  ASSERT_GT(near_n, 2000);
  ASSERT_GT(far_n, 2000);
  // Normalised residuals: unit spread on both sides of 1 m, no bias (5 % on the spread, with
  // a few thousand samples the standard error is ≈ 1.5 %).
  EXPECT_NEAR(std::sqrt(near_sum2 / near_n), 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(far_sum2 / far_n), 1.0, 0.05);
  EXPECT_NEAR(sum / (near_n + far_n), 0.0, 0.05);
}

TEST(LrfSimulatorTest, SunlitSurfacesAreNoisier) {
  const Scene scene = testing::still_scene(22, Light::kSunny);
  const UrgErrorModel model;
  const SimulatedTiltScan scan = scan_of(scene, model);
  double sum2 = 0;
  int n = 0;
  for (std::size_t j = 0; j < scan.raw.lines.size(); ++j)
    for (std::size_t i = 0; i < scan.truth[j].size(); ++i) {
      const StepTruth& t = scan.truth[j][i];
      const int mm = scan.raw.lines[j].ranges_mm[i];
      if (mm < 20 || t.flags != kStepSunlit) continue;
      const double z = (mm / 1000.0 - t.true_range_m) / model.sigma(t.true_range_m);
      sum2 += z * z;
      ++n;
    }
  ASSERT_GT(n, 2000);
  EXPECT_NEAR(std::sqrt(sum2 / n), 1.0 + model.sunlight_noise_gain, 0.08);
}

TEST(LrfSimulatorTest, EdgesGiveBlackSpotsAndMixedReturnsAndPetLetsTheBeamThrough) {
  const Scene scene = testing::still_scene(23);
  const UrgErrorModel model;
  const SimulatedTiltScan scan = scan_of(scene, model);
  int edges = 0, black = 0, mixed = 0, pet_pass = 0, codes = 0, repeats = 0;
  for (std::size_t j = 0; j < scan.raw.lines.size(); ++j)
    for (std::size_t i = 0; i < scan.truth[j].size(); ++i) {
      const StepTruth& t = scan.truth[j][i];
      const int mm = scan.raw.lines[j].ranges_mm[i];
      // Edge steps whose centre beam returned normally: black with the edge probability.
      if ((t.flags & kStepEdge) && !(t.flags & (kStepWeak | kStepNoReturn | kStepPetPass))) {
        ++edges;
        black += (t.flags & kStepBlackSpot) ? 1 : 0;
      }
      mixed += (t.flags & kStepMixed) ? 1 : 0;
      pet_pass += (t.flags & kStepPetPass) ? 1 : 0;
      repeats += (t.flags & kStepRepeated) ? 1 : 0;
      if (t.flags & kStepBlackSpot) {
        EXPECT_LT(mm, 20) << "black spots are URG error codes";
        ++codes;
      }
      if (t.flags & kStepMixed) {
        EXPECT_EQ(t.label, kLabelNone);
      }
    }
  ASSERT_GT(edges, 200);
  // About edge_black_spot_probability of the edge steps are black.
  EXPECT_NEAR(static_cast<double>(black) / edges, model.edge_black_spot_probability, 0.05);
  EXPECT_GT(mixed, 20);
  EXPECT_GT(pet_pass, 5);
  EXPECT_GT(codes, 100);
  EXPECT_GT(repeats, 1000);
}

TEST(LrfSimulatorTest, EveryStepIsMeasuredAtItsOwnTimeAndTilt) {
  SimulatedHead head(testing::still_scene(24), io::default_head_geometry());
  ASSERT_TRUE(head.move_to({0.0, 0.2, 0.0}));
  const head::Duration before = head.now();
  const lrf::RawScanLine line = head.scan();
  EXPECT_DOUBLE_EQ(line.time_s, head::to_seconds(before));
  EXPECT_EQ(head.now() - before, head::Duration(std::chrono::milliseconds(100)));
  EXPECT_EQ(line.ranges_mm.size(), 682u);
  EXPECT_DOUBLE_EQ(line.tilt_start, head.angles().beta);
  EXPECT_DOUBLE_EQ(line.tilt_end, head.angles().beta);
}

TEST(LrfSimulatorTest, RejectsInvalidErrorModels) {
  UrgErrorModel m;
  EXPECT_TRUE(m.validate().empty());
  m.pet_pass_probability = 0.9;
  EXPECT_FALSE(m.validate().empty());
  m = {};
  m.edge_jump_m = 0;
  EXPECT_FALSE(m.validate().empty());
}

}  // namespace
}  // namespace osr::sim

namespace osr::sim {
namespace {

// Shares of a scan's values: URG error codes (1…19) among all non-zero values, and valid
// values equal to their predecessor.
struct ScanShape {
  double code_share = 0;
  double repeat_share = 0;
  bool has_code_7 = false;
};

template <typename Lines>
ScanShape shape_of(const Lines& lines) {
  long nonzero = 0, codes = 0, valid = 0, repeats = 0;
  ScanShape s;
  for (const auto& line : lines) {
    int prev = -1;
    for (int v : line) {
      if (v != 0) ++nonzero;
      if (v > 0 && v < 20) {
        ++codes;
        s.has_code_7 = s.has_code_7 || v == 7;
      }
      if (v >= 20) {
        ++valid;
        repeats += v == prev ? 1 : 0;
      }
      prev = v;
    }
  }
  s.code_share = static_cast<double>(codes) / std::max(1L, nonzero);
  s.repeat_share = static_cast<double>(repeats) / std::max(1L, valid);
  return s;
}

// Held against the real URG-04LX scans of ../shared/data/lrf: the simulated scans have error
// codes (with 7, "neighbours also bad", among them) and runs of repeated values in shares of
// the same order. Bands, not a fit: the scenes differ (a hall seen level vs. a street seen
// tilted).
TEST(LrfSimulatorTest, ScansLookLikeRealUrg04lxScans) {
  const std::string path = std::string(OSR_SHARED_DIR) + "/data/lrf/urg04lx_exp2.dat";
  std::ifstream f(path);
  if (!f) GTEST_SKIP() << "no real scans at " << path;
  std::vector<std::vector<int>> real;
  std::string text;
  while (std::getline(f, text)) {
    std::istringstream in(text);
    std::vector<std::string> tokens;
    for (std::string t; in >> t;) tokens.push_back(t);
    if (tokens.size() < 24 + 682) continue;
    std::vector<int> ranges;
    for (std::size_t i = 24; i < 24 + 682; ++i) ranges.push_back(std::stoi(tokens[i]));
    real.push_back(ranges);
  }
  ASSERT_GT(real.size(), 600u);
  const SimulatedTiltScan scan = scan_of(testing::still_scene(25), UrgErrorModel{});
  std::vector<std::vector<int>> sim;
  for (const auto& line : scan.raw.lines)
    sim.emplace_back(line.ranges_mm.begin(), line.ranges_mm.end());
  const ScanShape r = shape_of(real), s = shape_of(sim);
  EXPECT_TRUE(r.has_code_7);
  EXPECT_TRUE(s.has_code_7);
  for (const ScanShape* x : {&r, &s}) {
    EXPECT_GT(x->code_share, 0.01);
    EXPECT_LT(x->code_share, 0.15);
    EXPECT_GT(x->repeat_share, 0.15);
    EXPECT_LT(x->repeat_share, 0.45);
  }
  std::printf("real: codes %.3f repeats %.3f | sim: codes %.3f repeats %.3f\n", r.code_share,
              r.repeat_share, s.code_share, s.repeat_share);
}

}  // namespace
}  // namespace osr::sim
