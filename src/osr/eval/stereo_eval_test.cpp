// osr eval stereo's target part on one scene: every scored target gets the LRF's measurement
// beside the stereo one, and the bins and the within-2 m figure count them.

#include "osr/eval/stereo_eval.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace osr::eval {
namespace {

TEST(StereoEvalTest, TargetsCarryTheLrfErrorBesideTheStereoError) {
  StereoEvalOptions o;
  o.pair_seeds = {};
  o.target_seeds = {12};  // a tuning seed with targets within 2 m
  const StereoEvalResult r = evaluate_stereo(o);
  ASSERT_FALSE(r.targets.empty());
  int within_2m = 0, in_bins = 0, lrf_measured = 0;
  for (const TargetResult& t : r.targets) {
    if (t.distance_m >= 0.5 && t.distance_m < 2.0) ++within_2m;
    if (t.lrf_measured) {
      ++lrf_measured;
      EXPECT_GT(t.lrf_points, 0u);
      EXPECT_LT(t.lrf_centre_error_mm, 100.0);  // matched within 100 mm
    }
    if (t.measured) {
      EXPECT_NEAR(t.centre_offset_mm.norm(), t.centre_error_mm, 1e-9);
    }
  }
  for (const DepthBin& b : r.depth_error) in_bins += b.targets;
  EXPECT_EQ(r.within_2m.targets, within_2m);
  EXPECT_GT(lrf_measured, 0);
  EXPECT_EQ(in_bins, static_cast<int>(r.targets.size()) -
                         static_cast<int>(std::count_if(
                             r.targets.begin(), r.targets.end(), [](const TargetResult& t) {
                               return t.distance_m < 0.5 || t.distance_m >= 4.0;
                             })));
  const nlohmann::json j = to_json(r);
  EXPECT_TRUE(j.at("within_2m").at("lrf").contains("median_centre_error_mm"));
  EXPECT_TRUE(j.at("targets").at(0).contains("lrf"));
}

}  // namespace
}  // namespace osr::eval
