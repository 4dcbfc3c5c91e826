#pragma once
// Runs the osr program and captures what it prints.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <string>

namespace osr::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline RunResult run_osr(const std::string& args) {
  // One stderr file per test process: ctest runs the test programs in parallel.
  const std::string err_file =
      std::string(::testing::TempDir()) + "osr_cli_stderr_" + std::to_string(getpid()) + ".txt";
  const std::string command = std::string(OSR_PROGRAM) + " " + args + " 2>" + err_file;
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    r.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), f))
      r.err.append(buffer.data(), n);
    std::fclose(f);
  }
  return r;
}

}  // namespace osr::testing
