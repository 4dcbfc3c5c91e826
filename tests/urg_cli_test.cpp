// osr urg against osr urg-emulator, as two processes talking over a pseudo-terminal.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace osr {
namespace {

struct Result {
  int exit_code = -1;
  std::string out;
};

// Runs `prefix` osr `args` (prefix: a wrapper such as timeout); stderr goes to a file of this
// process's own.
Result run_program(const std::string& prefix, const std::string& args) {
  const std::string err =
      std::string(::testing::TempDir()) + "osr_urg_cli_" + std::to_string(::getpid()) + ".err";
  Result r;
  FILE* pipe = popen((prefix + OSR_PROGRAM + " " + args + " 2>" + err).c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Result run(const std::string& args) { return run_program("", args); }

// `osr urg-emulator` as a child process, stopped with SIGTERM when the test is done.
class EmulatorProcess {
 public:
  explicit EmulatorProcess(const std::vector<std::string>& args) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      std::vector<char*> argv{const_cast<char*>(OSR_PROGRAM), const_cast<char*>("urg-emulator")};
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(OSR_PROGRAM, argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = ::fdopen(fds[0], "r");
  }
  ~EmulatorProcess() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
    }
    if (out_) std::fclose(out_);
  }
  // The first line the emulator prints: its pty.
  std::string first_line() {
    char line[256] = {};
    if (!out_ || !std::fgets(line, sizeof line, out_)) return {};
    std::string s(line);
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
};

TEST(UrgCliTest, UrgReadsScansFromTheEmulatorAsJson) {
  // The simulator's street, the head tilted 10° nose down.
  EmulatorProcess emulator({"--scene", "street:3", "--angles", "0,10,0", "--period-ms", "10",
                            "--duration", "60", "--faults", "checksum=0.2"});
  const std::string path = emulator.first_line();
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
}

TEST(UrgCliTest, UnlimitedStreamPrintsEachScanAsItArrives) {
  EmulatorProcess emulator({"--period-ms", "10", "--duration", "60"});
  const std::string path = emulator.first_line();
  ASSERT_EQ(path.rfind("/dev/pts/", 0), 0u) << path;
  // ^C after a few seconds: what arrived is already printed, one JSON object per line, and the
  // stream ends cleanly with the driver's figures.
  const Result r = run_program("timeout --preserve-status -s INT 3 ",
                               "urg --device " + path + " --scans 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::vector<nlohmann::json> lines;
  std::size_t start = 0, end;
  while ((end = r.out.find('\n', start)) != std::string::npos) {
    lines.push_back(nlohmann::json::parse(r.out.substr(start, end - start)));
    start = end + 1;
  }
  ASSERT_GE(lines.size(), 3u);  // info, at least one scan, stats
  EXPECT_EQ(lines.front()["info"]["version"]["PROT"], "SCIP 2.0");
  for (std::size_t k = 1; k + 1 < lines.size(); ++k)
    EXPECT_EQ(lines[k]["scan"]["ranges_mm"].size(), 682u) << k;
  EXPECT_EQ(lines.back()["stats"]["scans"].get<std::size_t>(), lines.size() - 2);
}

TEST(UrgCliTest, RunOnTheEmulatedHeadReportsFramesScansAndFaults) {
  const std::string small =
      "run --head emulated --frames 4 --max-frames 4 --sweep-every 2 "
      "--sweep-lines 3 --json";
  const Result r = run(small);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["tilt_scans"], 2);
  EXPECT_EQ(j["scans"], 6);
  EXPECT_TRUE(j["faults"].empty());
  EXPECT_TRUE(j["detections"].is_array());

  // A board that goes silent during the first sweep: the run stops, says why, exit 1, and
  // the broken sweep is not counted.
  const Result silent = run(small + " --motor-faults silent=20");
  EXPECT_EQ(silent.exit_code, 1);
  const nlohmann::json s = nlohmann::json::parse(silent.out);
  EXPECT_EQ(s["tilt_scans"], 0);
  EXPECT_EQ(s["scans"], 0);
  ASSERT_FALSE(s["faults"].empty());
  EXPECT_EQ(s["faults"].back()["source"], "motor");
  EXPECT_EQ(s["faults"].back()["recovered"], false);

  EXPECT_EQ(run("run --head hw").exit_code, 2);  // hw needs --config
  EXPECT_EQ(run("run --head emulated --motor-faults nope=1").exit_code, 2);
}

TEST(UrgCliTest, BadArgumentsAndMissingDevices) {
  EXPECT_EQ(run("urg").exit_code, 2);  // --device is required
  EXPECT_EQ(run("urg --device /nonexistent/tty").exit_code, 1);
  EXPECT_EQ(run("urg --device /dev/null --scans 1").exit_code, 1);  // not a tty
  EXPECT_EQ(run("urg-emulator --faults checksum=3").exit_code, 2);
  EXPECT_EQ(run("urg-emulator --scene nope").exit_code, 2);
  EXPECT_EQ(run("urg-emulator --scene street:0").exit_code, 2);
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
