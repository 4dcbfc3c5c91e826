#include "osr/core/error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace osr {
namespace {

struct FakeOptions {
  double step = 1.0;
  std::string validate() const { return step > 0 ? "" : "step must be > 0"; }
};

TEST(ErrorTest, RequireValidNamesTheEntryPointAndTheProblem) {
  EXPECT_NO_THROW(require_valid(FakeOptions{}, "f"));
  try {
    require_valid(FakeOptions{.step = 0.0}, "find_planes_psf");
    FAIL() << "no exception";
  } catch (const InvalidOptions& e) {
    EXPECT_STREQ(e.what(), "find_planes_psf: step must be > 0");
  }
}

TEST(ErrorTest, CheckThrowsAContractViolationNamingTheCondition) {
  const int size = 3;
  EXPECT_NO_THROW(OSR_CHECK(size == 3, "size"));
  try {
    OSR_CHECK(size == 4, "normals must match the grid");
    FAIL() << "no exception";
  } catch (const Error& e) {  // every osr error is an osr::Error
    const std::string what = e.what();
    EXPECT_NE(what.find("normals must match the grid"), std::string::npos) << what;
    EXPECT_NE(what.find("size == 4"), std::string::npos) << what;
    EXPECT_NE(what.find("error_test.cpp"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace osr
