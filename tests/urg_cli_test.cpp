// osr urg against osr urg-emulator, as two processes talking over a pseudo-terminal.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace osr {
namespace {

struct Result {
  int exit_code = -1;
  std::string out;
};

// Runs osr with `args`; stderr goes to a file of this process's own.
Result run(const std::string& args) {
  const std::string err =
      std::string(::testing::TempDir()) + "osr_urg_cli_" + std::to_string(::getpid()) + ".err";
  Result r;
  FILE* pipe = popen((std::string(OSR_PROGRAM) + " " + args + " 2>" + err).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(UrgCliTest, UrgReadsScansFromTheEmulatorAsJson) {
  // The emulator stops by itself after 3 s; its first line is the pty path.
  FILE* emulator = popen(
      (std::string(OSR_PROGRAM) + " urg-emulator --period-ms 10 --duration 3 --faults checksum=0.2 "
                                  "2>/dev/null")
          .c_str(),
      "r");
  ASSERT_NE(emulator, nullptr);
  char line[256] = {};
  ASSERT_NE(std::fgets(line, sizeof line, emulator), nullptr);
  std::string path(line);
  while (!path.empty() && path.back() == '\n') path.pop_back();
  ASSERT_EQ(path.rfind("/dev/pts/", 0), 0u) << path;

  const Result r = run("urg --device " + path + " --scans 20 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["info"]["version"]["PROT"], "SCIP 2.0");
  EXPECT_EQ(j["info"]["parameters"]["AMAX"], "725");
  ASSERT_EQ(j["scans"].size(), 20u);
  EXPECT_EQ(j["scans"][0]["ranges_mm"].size(), 682u);
  EXPECT_TRUE(j["scans"][0].contains("timestamp"));
  EXPECT_EQ(j["stats"]["scans"], 20);
  EXPECT_EQ(j["stats"]["dropped_scans"], j["stats"]["checksum_errors"]);

  const Result csv = run("urg --device " + path + " --scans 2 --csv");
  ASSERT_EQ(csv.exit_code, 0);
  EXPECT_EQ(csv.out.rfind("timestamp_ms,step44,step45,", 0), 0u);
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 3);
  pclose(emulator);
}

TEST(UrgCliTest, BadArgumentsAndMissingDevices) {
  EXPECT_EQ(run("urg").exit_code, 2);  // --device is required
  EXPECT_EQ(run("urg --device /nonexistent/tty").exit_code, 1);
  EXPECT_EQ(run("urg --device /dev/null --scans 1").exit_code, 1);  // not a tty
  EXPECT_EQ(run("urg-emulator --faults checksum=3").exit_code, 2);
  EXPECT_EQ(run("urg-emulator --scene nope").exit_code, 2);
  EXPECT_EQ(run("urg-emulator --period-ms 0").exit_code, 2);
  EXPECT_EQ(run("urg-emulator --link /dev/null").exit_code, 1);  // never overwrites a file
}

TEST(UrgCliTest, BenchLrfReportsThroughputAndTheRatioToTheDevice) {
  const Result r = run("bench lrf --frames 50 --json");
  ASSERT_EQ(r.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["what"], "lrf");
  EXPECT_GT(j["figures"]["decode_mb_per_s"].get<double>(), 0.0);
  EXPECT_EQ(j["figures"]["device_scans_per_s"], 10.0);
  EXPECT_EQ(j["figures"]["frames"], 50.0);
  EXPECT_NEAR(j["figures"]["ratio_vs_device"].get<double>(),
              j["figures"]["decode_scans_per_s"].get<double>() / 10.0, 1e-9);
}

}  // namespace
}  // namespace osr
