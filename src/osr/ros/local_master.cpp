#include "osr/ros/local_master.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "osr/core/error.hpp"

extern char** environ;

namespace osr::ros {
namespace {

using Clock = std::chrono::steady_clock;

// True once something accepts TCP connections on 127.0.0.1:port.
bool accepts(int port) {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(s);
  return ok;
}

}  // namespace

int free_loopback_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  const bool ok = ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  ::close(s);
  return ok ? ntohs(a.sin_port) : -1;
}

pid_t spawn_process(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int wait_process(pid_t pid, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < end) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

bool LocalMaster::available() { return std::system("command -v rosmaster >/dev/null 2>&1") == 0; }

LocalMaster::LocalMaster(const std::string& dir) {
  if (!available()) throw Error("rosmaster is not installed (Debian: python3-rosmaster)");
  const int port = free_loopback_port();
  if (port < 0) throw Error("no free TCP port on 127.0.0.1 for a rosmaster");
  uri_ = "http://127.0.0.1:" + std::to_string(port) + "/";
  ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
  ::setenv("ROS_IP", "127.0.0.1", 1);
  ::setenv("ROS_HOME", dir.c_str(), 1);
  pid_ = spawn_process({"rosmaster", "--core", "-p", std::to_string(port)}, dir + "/master.log");
  if (pid_ < 0) throw Error("cannot start rosmaster");
  const auto end = Clock::now() + std::chrono::seconds(20);
  while (!accepts(port) && Clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!accepts(port)) {
    wait_process(pid_, 0);
    throw Error("rosmaster did not start on port " + std::to_string(port) + " (see " + dir +
                "/master.log)");
  }
}

LocalMaster::~LocalMaster() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGINT);
  wait_process(pid_, 10);
}

}  // namespace osr::ros
