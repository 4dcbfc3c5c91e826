#pragma once
// A raw pseudo-terminal for the emulators: the master side the emulator reads and writes
// (non-blocking), the slave path a client opens like a serial port, and the emulator's own
// slave descriptor that keeps the line raw (no echo) while clients come and go.

#include <string>

namespace osr::urg_emulator {

struct RawPty {
  int master = -1;
  int slave = -1;
  std::string slave_path;
};

// Throws osr::Error when no pty can be had.
RawPty open_raw_pty();
void close_raw_pty(RawPty& pty);

}  // namespace osr::urg_emulator
