#include "osr/io/read_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>

#include "osr/io/config_error.hpp"
#include "osr/io/eigen_model_file.hpp"
#include "osr/io/head_config.hpp"
#include "osr/io/pcd.hpp"
#include "osr/io/scan_raw.hpp"

namespace osr::io {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

long max_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// A special file must be refused at once: no wait for a FIFO's writer, no read of /dev/zero.
// The bounds are the (1 s, 100 MB) and far above what a refusal takes (microseconds,
// no allocation), so they fail only when the reader blocks or reads.
void expect_refused_fast(const std::string& path, const std::string& expected) {
  const long rss_before = max_rss_kib();
  const auto t0 = std::chrono::steady_clock::now();
  const std::function<void()> readers[] = {
      [&] { read_pcd(path); },
      [&] { read_scan_raw(path); },
      [&] { load_head_config(path); },
      [&] { read_eigen_model(path); },
      [&] { read_regular_file(path, kMaxCloudBytes, "test"); },
  };
  for (const auto& read : readers) {
    const std::string e = error_of(read);
    EXPECT_EQ(e.rfind(path + ": is " + expected, 0), 0u) << e;
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
  EXPECT_LT(max_rss_kib() - rss_before, 100 * 1024);
}

TEST(ReadFileTest, FifoIsRefusedWithoutWaitingForAWriter) {
  const fs::path fifo = fs::path(::testing::TempDir()) / "osr_read_file_test.fifo";
  fs::remove(fifo);
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expect_refused_fast(fifo.string(), "a FIFO (named pipe), expected a regular");
  fs::remove(fifo);
}

TEST(ReadFileTest, DevZeroIsRefusedWithoutReadingIt) {
  expect_refused_fast("/dev/zero", "a device, expected a regular");
}

TEST(ReadFileTest, FolderIsNamedAsAFolder) {
  expect_refused_fast(::testing::TempDir(), "a folder, expected a regular");
}

TEST(ReadFileTest, MissingAndOversizedFilesAreOneLine) {
  EXPECT_EQ(error_of([] { read_regular_file("/nonexistent/a.yaml", 10, "YAML"); }),
            "/nonexistent/a.yaml: no such YAML file");
  const fs::path big = fs::path(::testing::TempDir()) / "osr_read_file_big.txt";
  std::ofstream(big) << std::string(11, 'x');
  EXPECT_EQ(error_of([&] { read_regular_file(big.string(), 10, "YAML"); }),
            big.string() + ": is 11 bytes; a YAML file is at most 10 bytes");
  EXPECT_EQ(read_regular_file(big.string(), 11, "YAML"), std::string(11, 'x'));
  fs::remove(big);
}

}  // namespace
}  // namespace osr::io
