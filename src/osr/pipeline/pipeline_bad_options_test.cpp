// The pipeline's options refuse what cannot work, with a message naming the field.

#include <gtest/gtest.h>

#include "osr/pipeline/pipeline_options.hpp"

namespace osr::pipeline {
namespace {

TEST(PipelineBadOptions, DefaultsAreValid) { EXPECT_EQ(PipelineOptions{}.validate(), ""); }

TEST(PipelineBadOptions, EachBadFieldIsNamed) {
  PipelineOptions o;
  o.retries.max_grasp_attempts = 0;
  EXPECT_NE(o.validate().find("max_grasp_attempts"), std::string::npos);
  o = {};
  o.search_pans.clear();
  EXPECT_NE(o.validate().find("search_pans"), std::string::npos);
  o = {};
  o.timeouts.scan_s = 0;
  EXPECT_NE(o.validate().find("timeout"), std::string::npos);
  o = {};
  o.scan_lines = 1;
  EXPECT_NE(o.validate().find("scan_lines"), std::string::npos);
  o = {};
  o.search_sweep_lines = 1;
  EXPECT_NE(o.validate().find("search_sweep_lines"), std::string::npos);
  o = {};
  o.search_sweep_half_deg = 0;
  EXPECT_NE(o.validate().find("search_sweep_half_deg"), std::string::npos);
  o = {};
  o.max_seconds = -1;
  EXPECT_NE(o.validate().find("max_seconds"), std::string::npos);
}

}  // namespace
}  // namespace osr::pipeline
