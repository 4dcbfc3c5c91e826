#pragma once
// Shared pieces of the vision tests: small synthetic template sets and models.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <vector>

#include "osr/synthetic/synthetic_bottles.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr::vision::testing {

// kinds × rotations synthetic templates and a model trained on them with K eigen-images.
struct TrainedSet {
  std::vector<cv::Mat> templates;
  EigenModel model;
};

inline TrainedSet trained_set(int kinds, int rotations, int k) {
  TrainedSet s;
  s.templates = synthetic::synthetic_template_set(kinds, rotations);
  TrainingOptions o;
  o.k = k;
  TrainingResult r = train_eigen_model(s.templates, o);
  EXPECT_TRUE(r.model.has_value()) << r.error;
  if (r.model) s.model = std::move(*r.model);
  return s;
}

}  // namespace osr::vision::testing
