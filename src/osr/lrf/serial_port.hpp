#pragma once
// The byte transport under the URG driver: an interface (real port | pseudo-terminal | a
// test's fake) and its termios implementation, raw 8N1 with timeouts on every call.

#include <chrono>
#include <memory>
#include <string>
#include <string_view>

namespace osr::lrf {

enum class IoStatus {
  kOk,       // bytes moved
  kTimeout,  // nothing within the timeout
  kClosed,   // the device is gone (hang-up, EIO, unplugged)
};

class SerialTransport {
 public:
  virtual ~SerialTransport() = default;
  // Reads up to `max` bytes into `buffer`, waiting at most `timeout` for the first byte;
  // `*got` is the count read (0 unless kOk).
  virtual IoStatus read(char* buffer, std::size_t max, std::chrono::milliseconds timeout,
                        std::size_t* got) = 0;
  // Writes all of `bytes` within `timeout`.
  virtual IoStatus write(std::string_view bytes, std::chrono::milliseconds timeout) = 0;
  // Drops whatever the device sent that was not read yet.
  virtual void discard_input() = 0;
  // The device path, for messages.
  virtual std::string name() const = 0;
};

struct SerialPortOptions {
  int baud = 115200;  // bit rate; the URG-04LX's USB port ignores it, a pty accepts any
  std::string validate() const;
};

// A tty (a CDC-ACM port such as /dev/ttyACM0, or a pty slave) in raw mode.
class SerialPort final : public SerialTransport {
 public:
  // Opens `path` (O_RDWR | O_NOCTTY), sets raw 8N1 at options.baud; nullptr and `*error` set
  // when the path does not exist, is not a tty or cannot be configured (a device that is not
  // there is a value, not an error). Bad options throw osr::InvalidOptions.
  static std::unique_ptr<SerialPort> open(const std::string& path, const SerialPortOptions& options,
                                          std::string* error);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  IoStatus read(char* buffer, std::size_t max, std::chrono::milliseconds timeout,
                std::size_t* got) override;
  IoStatus write(std::string_view bytes, std::chrono::milliseconds timeout) override;
  void discard_input() override;
  std::string name() const override { return path_; }

 private:
  SerialPort(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_;
  std::string path_;
};

}  // namespace osr::lrf
