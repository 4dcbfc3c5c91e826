#include "osr/lrf/serial_port.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "osr/core/error.hpp"

namespace osr::lrf {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// Long enough for bytes to cross a pseudo-terminal on a loaded machine; only reached when a
// test fails (the reads return as soon as the bytes are there).
constexpr milliseconds kCrossing(2000);
// A read timeout that a test waits out on purpose.
constexpr milliseconds kShortTimeout(20);

// The master side of a pseudo-terminal (as urg_emulator::PtyEmulator makes one); the slave's
// path is what SerialPort opens.
class Pty {
 public:
  Pty() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    char name[128];
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0 ||
        ::ptsname_r(master_, name, sizeof name) != 0)
      return;
    slave_path_ = name;
  }
  ~Pty() { close_master(); }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  bool ok() const { return master_ >= 0 && !slave_path_.empty(); }
  const std::string& slave_path() const { return slave_path_; }
  void close_master() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }

  void write(const std::string& bytes) {
    ASSERT_EQ(::write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  // Up to `n` bytes, waiting at most `timeout` in all.
  std::string read(std::size_t n, milliseconds timeout) {
    std::string out;
    const Clock::time_point deadline = Clock::now() + timeout;
    while (out.size() < n) {
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
      pollfd p{master_, POLLIN, 0};
      if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
      char buffer[4096];
      const ssize_t r = ::read(master_, buffer, std::min(sizeof buffer, n - out.size()));
      if (r <= 0) break;
      out.append(buffer, static_cast<std::size_t>(r));
    }
    return out;
  }

 private:
  int master_ = -1;
  std::string slave_path_;
};

// Up to `n` bytes from `port`, waiting at most `timeout` in all.
std::string read_from(SerialPort& port, std::size_t n, milliseconds timeout) {
  std::string out;
  const Clock::time_point deadline = Clock::now() + timeout;
  while (out.size() < n) {
    const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) break;
    char buffer[4096];
    std::size_t got = 0;
    if (port.read(buffer, std::min(sizeof buffer, n - out.size()), left, &got) != IoStatus::kOk)
      break;
    out.append(buffer, got);
  }
  return out;
}

std::unique_ptr<SerialPort> open_port(const std::string& path, std::string* error,
                                      int baud = 115200) {
  return SerialPort::open(path, SerialPortOptions{baud}, error);
}

TEST(SerialPortTest, OpensAPseudoTerminalAndNamesIt) {
  Pty pty;
  ASSERT_TRUE(pty.ok()) << "no pseudo-terminal";
  std::string error;
  const auto port = open_port(pty.slave_path(), &error);
  ASSERT_NE(port, nullptr) << error;
  EXPECT_EQ(port->name(), pty.slave_path());
  EXPECT_EQ(error, "");
}

TEST(SerialPortTest, WriteAndReadRoundTripThroughThePty) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  std::string error;
  const auto port = open_port(pty.slave_path(), &error);
  ASSERT_NE(port, nullptr) << error;
  ASSERT_EQ(port->write("GD0044072501\n", kCrossing), IoStatus::kOk);
  EXPECT_EQ(pty.read(13, kCrossing), "GD0044072501\n");
  // A reply of a whole scan's size (2134 bytes, SCIP2.md §5) comes through in pieces.
  std::string reply;
  for (int k = 0; k < 2134; ++k) reply += static_cast<char>('0' + k % 64);
  pty.write(reply);
  EXPECT_EQ(read_from(*port, reply.size(), kCrossing), reply);
}

TEST(SerialPortTest, PortIsRawNoLineBufferingEchoOrNewlineTranslation) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  std::string error;
  const auto port = open_port(pty.slave_path(), &error);
  ASSERT_NE(port, nullptr) << error;
  // A canonical tty would hold "00P" until a newline and turn CR into LF.
  pty.write("00P\r");
  EXPECT_EQ(read_from(*port, 4, kCrossing), "00P\r");
  // No echo of what the device sent back to it.
  EXPECT_EQ(pty.read(1, kShortTimeout), "");
  // LF goes out as LF, not CR LF.
  ASSERT_EQ(port->write("QT\nRS\n", kCrossing), IoStatus::kOk);
  EXPECT_EQ(pty.read(6, kCrossing), "QT\nRS\n");
}

TEST(SerialPortTest, ReadTimesOutWithoutHangingWhenNothingComes) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  std::string error;
  const auto port = open_port(pty.slave_path(), &error);
  ASSERT_NE(port, nullptr) << error;
  char buffer[16];
  std::size_t got = 99;
  const Clock::time_point start = Clock::now();
  EXPECT_EQ(port->read(buffer, sizeof buffer, kShortTimeout, &got), IoStatus::kTimeout);
  const auto waited = Clock::now() - start;
  EXPECT_EQ(got, 0u);
  EXPECT_GE(waited, kShortTimeout - milliseconds(1));  // poll may round down by a tick
  EXPECT_LT(waited, kCrossing);
}

TEST(SerialPortTest, DiscardInputDropsBytesNotReadYet) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  std::string error;
  const auto port = open_port(pty.slave_path(), &error);
  ASSERT_NE(port, nullptr) << error;
  pty.write("stale reply\n");
  EXPECT_EQ(read_from(*port, 1, kCrossing), "s");  // the bytes have arrived
  port->discard_input();
  char buffer[16];
  std::size_t got = 0;
  EXPECT_EQ(port->read(buffer, sizeof buffer, kShortTimeout, &got), IoStatus::kTimeout);
  pty.write("fresh\n");
  EXPECT_EQ(read_from(*port, 6, kCrossing), "fresh\n");
}

TEST(SerialPortTest, OtherSideHangingUpIsReportedAsClosed) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  std::string error;
  const auto port = open_port(pty.slave_path(), &error);
  ASSERT_NE(port, nullptr) << error;
  pty.close_master();  // the device is unplugged
  char buffer[16];
  std::size_t got = 0;
  const Clock::time_point start = Clock::now();
  EXPECT_EQ(port->read(buffer, sizeof buffer, kCrossing, &got), IoStatus::kClosed);
  EXPECT_LT(Clock::now() - start, kCrossing) << "a hang-up must not wait for the timeout";
}

TEST(SerialPortTest, PathThatDoesNotExistGivesAClearError) {
  std::string error;
  EXPECT_EQ(open_port("/nonexistent/ttyACM9", &error), nullptr);
  EXPECT_EQ(error, "/nonexistent/ttyACM9: No such file or directory");
}

TEST(SerialPortTest, FileThatIsNotATtyIsRefused) {
  const std::string path = ::testing::TempDir() + "osr_serial_port_" + std::to_string(getpid());
  std::ofstream(path) << "not a tty";
  std::string error;
  EXPECT_EQ(open_port(path, &error), nullptr);
  EXPECT_NE(error.find(path + ": not a serial port"), std::string::npos) << error;
  std::filesystem::remove(path);
}

TEST(SerialPortTest, BaudRateThatTermiosLacksIsRefusedBeforeOpening) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  std::string error;
  // Options are checked at the entry point (docs/errors.md): a bad baud is an InvalidOptions.
  EXPECT_THROW(open_port(pty.slave_path(), &error, 12345), InvalidOptions);
  EXPECT_EQ(SerialPortOptions{12345}.validate().empty(), false);
  EXPECT_EQ(SerialPortOptions{19200}.validate(), "");
  EXPECT_NE(open_port(pty.slave_path(), &error, 19200), nullptr) << error;
}

}  // namespace
}  // namespace osr::lrf
