#pragma once
// The URG-04LX emulator on a pseudo-terminal: a pty whose slave side a client (osr's driver,
// or Hokuyo's own C library) opens like /dev/ttyACM0, answered by UrgProtocol in real time,
// with faults injected on demand: wrong checksums, dropped bytes, the device unplugged and
// plugged back, stalls and slow replies.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "osr/urg_emulator/range_source.hpp"
#include "osr/urg_emulator/urg_protocol.hpp"

namespace osr::urg_emulator {

struct FaultOptions {
  double checksum_error_rate = 0.0;  // probability that a scan frame has one wrong line sum
  double drop_byte_rate = 0.0;       // probability that a scan frame loses one random byte
  int hangup_after_scans = 0;        // 0 = never; else the port vanishes after every N frames
  double hangup_s = 0.5;             // s, how long the port stays away before it comes back
  double slow_reply_s = 0.0;         // s, delay before every command reply
  int stall_after_scans = 0;         // 0 = never; else the stream stops after every N frames…
  double stall_s = 1.5;              // s, …for this long (frames due meanwhile are lost)
  std::string validate() const;
  bool any() const;
};
// "checksum=0.05,drop=0.02,hangup=50,hangup_s=0.5,slow=0.2,stall=30,stall_s=1.5" (any subset,
// or "none"); empty `*error` on success.
FaultOptions parse_faults(std::string_view text, std::string* error);

struct PtyEmulatorOptions {
  double scan_period_s = 0.1;    // s per scan (the device's 100 ms; tests may go faster)
  std::string link;              // when set: a symlink kept pointing at the current pty slave
  std::uint64_t fault_seed = 1;  // seed of the fault injection
  FaultOptions faults;
  bool boot_scip1 = false;       // power on speaking SCIP 1.1 (the host must send SCIP2.0)
  std::size_t max_log = 100000;  // sent scans kept in the log
  std::string validate() const;
};

// One frame as sent, and whether a fault was injected into it.
struct LoggedScan {
  SentScan scan;
  bool faulted = false;
};

struct EmulatorCounters {
  std::size_t frames = 0;  // scan frames sent
  std::size_t checksum_faults = 0;
  std::size_t dropped_bytes = 0;
  std::size_t hangups = 0;
  std::size_t stalls = 0;
  std::size_t commands = 0;
};

class PtyEmulator {
 public:
  PtyEmulator(PtyEmulatorOptions options, RangeSource& ranges, UrgParameters urg = {},
              UrgIdentity identity = {});
  ~PtyEmulator();
  PtyEmulator(const PtyEmulator&) = delete;
  PtyEmulator& operator=(const PtyEmulator&) = delete;

  // Creates the pty (and the link); returns the path clients open: the link when set, else
  // the slave. Throws std::runtime_error when no pty can be had.
  std::string open();
  // Serves until `stop` is true (checked every 20 ms). Call after open().
  void run(const std::atomic<bool>& stop);

  std::string slave_path() const;
  std::vector<LoggedScan> log() const;
  EmulatorCounters counters() const;

 private:
  struct Server;  // one run()'s serving loop, stage by stage (pty_emulator.cpp)

  void open_pty();
  void close_pty();
  void write_bytes(std::string_view bytes);
  std::string inject(const SentScan& s, bool* faulted);

  PtyEmulatorOptions options_;
  UrgProtocol protocol_;
  std::mt19937_64 rng_;
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
  std::string input_;
  mutable std::mutex mutex_;
  std::vector<LoggedScan> log_;
  EmulatorCounters counters_;
};

}  // namespace osr::urg_emulator
