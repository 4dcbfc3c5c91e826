#include "osr/lrf/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "osr/core/error.hpp"

namespace osr::lrf {

namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    default:
      return B0;
  }
}

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() < 0 ? 0 : static_cast<int>(left.count());
}

}  // namespace

std::string SerialPortOptions::validate() const {
  return speed_of(baud) == B0 ? "baud must be one of 9600 … 500000 (termios rates)" : "";
}

std::unique_ptr<SerialPort> SerialPort::open(const std::string& path,
                                             const SerialPortOptions& options, std::string* error) {
  auto set_error = [&](const std::string& what) {
    if (error) *error = path + ": " + what;
  };
  require_valid(options, "SerialPort::open");
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    set_error(std::strerror(errno));
    return nullptr;
  }
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    set_error(std::string("not a serial port: ") + std::strerror(errno));
    ::close(fd);
    return nullptr;
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | PARENB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  cfsetispeed(&tio, speed_of(options.baud));
  cfsetospeed(&tio, speed_of(options.baud));
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    set_error(std::string("cannot set raw mode: ") + std::strerror(errno));
    ::close(fd);
    return nullptr;
  }
  tcflush(fd, TCIOFLUSH);
  return std::unique_ptr<SerialPort>(new SerialPort(fd, path));
}

SerialPort::~SerialPort() { ::close(fd_); }

IoStatus SerialPort::read(char* buffer, std::size_t max, std::chrono::milliseconds timeout,
                          std::size_t* got) {
  *got = 0;
  const Clock::time_point deadline = Clock::now() + timeout;
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    const int n = ::poll(&p, 1, remaining_ms(deadline));
    if (n < 0) {
      if (errno == EINTR) continue;
      return IoStatus::kClosed;
    }
    if (n == 0) return IoStatus::kTimeout;
    if (p.revents & POLLIN) {
      const ssize_t r = ::read(fd_, buffer, max);
      if (r > 0) {
        *got = static_cast<std::size_t>(r);
        return IoStatus::kOk;
      }
      if (r == 0) return IoStatus::kClosed;  // end of file: the other side hung up
      if (errno == EAGAIN || errno == EINTR) continue;
      return IoStatus::kClosed;  // EIO: the device vanished
    }
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return IoStatus::kClosed;
  }
}

IoStatus SerialPort::write(std::string_view bytes, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  while (!bytes.empty()) {
    const ssize_t w = ::write(fd_, bytes.data(), bytes.size());
    if (w > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(w));
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) return IoStatus::kClosed;
    pollfd p{fd_, POLLOUT, 0};
    const int n = ::poll(&p, 1, remaining_ms(deadline));
    if (n == 0) return IoStatus::kTimeout;
    if (n > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) return IoStatus::kClosed;
  }
  return IoStatus::kOk;
}

void SerialPort::discard_input() { tcflush(fd_, TCIFLUSH); }

}  // namespace osr::lrf
