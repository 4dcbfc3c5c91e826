#include "osr/eval/bench_report.hpp"

#include <gtest/gtest.h>

#include "osr/core/error.hpp"

namespace osr::eval {
namespace {

TEST(BenchHarnessTest, ReportHasTheSharedShape) {
  BenchReport report("unit", {.warmup_runs = 1, .runs = 3, .max_seconds = 1});
  int calls = 0;
  report.time_case("a", [&] { ++calls; });
  report.time_case("b", [&] { ++calls; });
  report.add_ratio("a", "b");
  EXPECT_EQ(calls, 8);  // (1 warm-up + 3 timed) × 2
  const auto j = report.to_json();
  EXPECT_EQ(j["what"], "unit");
  EXPECT_EQ(j["cases"].size(), 2u);
  EXPECT_EQ(j["cases"][0]["runs"], 3);
  EXPECT_TRUE(j["ratios"].contains("a/b"));
  EXPECT_TRUE(j["machine"].contains("cpus"));
  EXPECT_THROW(report.add_ratio("a", "missing"), ContractViolation);
}

TEST(BenchHarnessTest, MedianOfEvenAndOddCounts) {
  EXPECT_DOUBLE_EQ((BenchCase{"x", {3, 1, 2}}).median_ms(), 2.0);
  EXPECT_DOUBLE_EQ((BenchCase{"x", {4, 1, 2, 3}}).median_ms(), 2.5);
}

}  // namespace
}  // namespace osr::eval
