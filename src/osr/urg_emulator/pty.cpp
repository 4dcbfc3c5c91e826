#include "osr/urg_emulator/pty.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "osr/core/error.hpp"

namespace osr::urg_emulator {

RawPty open_raw_pty() {
  const int m = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (m < 0) throw osr::Error(std::string("posix_openpt: ") + std::strerror(errno));
  char name[128];
  if (::grantpt(m) != 0 || ::unlockpt(m) != 0 || ::ptsname_r(m, name, sizeof name) != 0) {
    ::close(m);
    throw osr::Error(std::string("pty: ") + std::strerror(errno));
  }
  // Our own slave descriptor keeps the line raw before a client opens it (no echo of our
  // output back to us) and keeps the master readable while clients come and go.
  const int s = ::open(name, O_RDWR | O_NOCTTY);
  if (s < 0) {
    ::close(m);
    throw osr::Error(std::string(name) + ": " + std::strerror(errno));
  }
  termios tio{};
  tcgetattr(s, &tio);
  cfmakeraw(&tio);
  cfsetispeed(&tio, B115200);
  cfsetospeed(&tio, B115200);
  tcsetattr(s, TCSANOW, &tio);
  ::fcntl(m, F_SETFL, ::fcntl(m, F_GETFL) | O_NONBLOCK);
  return {m, s, name};
}

void close_raw_pty(RawPty& pty) {
  if (pty.slave >= 0) ::close(pty.slave);
  if (pty.master >= 0) ::close(pty.master);
  pty.master = pty.slave = -1;
}

}  // namespace osr::urg_emulator
