#include "osr/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "osr/io/config_error.hpp"

namespace osr::io {
namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFileTest, ReplacesAnExistingFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "osr_atomic_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.bin";
  std::ofstream(path) << "old";
  write_file_atomically(path.string(), std::string("new\0bytes", 9));
  EXPECT_EQ(read_all(path), std::string("new\0bytes", 9));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bin.tmp"));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFileTest, UnwritablePlaceIsAnInputErrorNamingThePath) {
  try {
    write_file_atomically("/nonexistent/dir/out.bin", "x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/out.bin: cannot open for writing");
  }
}

}  // namespace
}  // namespace osr::io
