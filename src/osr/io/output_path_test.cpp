#include "osr/io/output_path.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "osr/io/config_error.hpp"

namespace osr::io {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::string& path, bool force) {
  try {
    check_output_file(path, force, "--out");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OutputPathTest, ExistingFileNeedsForce) {
  const fs::path p = fs::path(::testing::TempDir()) / "osr_output_path_test.bin";
  std::ofstream(p) << "old";
  EXPECT_EQ(error_of(p.string(), false),
            p.string() + ": key '--out': already exists; pass --force to replace it");
  EXPECT_EQ(error_of(p.string(), true), "no error");
  fs::remove(p);
  EXPECT_EQ(error_of(p.string(), false), "no error");
}

TEST(OutputPathTest, MissingFolderAndFolderAsFileAreRefused) {
  EXPECT_EQ(error_of("/nonexistent/dir/m.osr", true),
            "/nonexistent/dir/m.osr: key '--out': folder /nonexistent/dir does not exist");
  EXPECT_EQ(error_of(::testing::TempDir(), true).find("is a folder"),
            ::testing::TempDir().size() + std::string(": key '--out': ").size());
  EXPECT_NE(error_of("/dev/null", true).find("not a regular file"), std::string::npos);
  EXPECT_EQ(error_of("plain_name_in_cwd.osr", false), "no error");
}

}  // namespace
}  // namespace osr::io
