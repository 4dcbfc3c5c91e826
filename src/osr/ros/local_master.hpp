#pragma once
// A rosmaster of our own on a free loopback port, for the node test and `osr bench ros`:
// started as a child process, ROS_MASTER_URI/ROS_IP/ROS_HOME pointed at it, stopped (SIGINT,
// then SIGKILL) when this goes away. No ROS header: C++20 code includes it.

#include <sys/types.h>

#include <string>
#include <vector>

namespace osr::ros {

// A free TCP port on 127.0.0.1 (bound and released), or −1.
int free_loopback_port();

// Starts `argv` with stdout and stderr into `log`; −1 when it cannot be started.
pid_t spawn_process(const std::vector<std::string>& argv, const std::string& log);
// Waits up to `timeout_s` for `pid`; its exit code (128 + signal when killed by one), or −1
// when it did not end in time (it is killed then).
int wait_process(pid_t pid, double timeout_s);

class LocalMaster {
 public:
  // Throws osr::Error when rosmaster is not installed or does not start within 20 s. Writes
  // its log and ROS_HOME under `dir`.
  explicit LocalMaster(const std::string& dir);
  ~LocalMaster();
  LocalMaster(const LocalMaster&) = delete;
  LocalMaster& operator=(const LocalMaster&) = delete;

  const std::string& uri() const { return uri_; }
  static bool available();  // rosmaster is on the PATH

 private:
  pid_t pid_ = -1;
  std::string uri_;
};

}  // namespace osr::ros
