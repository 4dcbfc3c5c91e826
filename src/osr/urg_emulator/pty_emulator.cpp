#include "osr/urg_emulator/pty_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "osr/core/error.hpp"
#include "osr/urg_emulator/detail/fault_list.hpp"
#include "osr/urg_emulator/pty.hpp"

namespace osr::urg_emulator {

namespace {

using Clock = std::chrono::steady_clock;

void sleep_s(double s, const std::atomic<bool>& stop) {
  const Clock::time_point until =
      Clock::now() + std::chrono::microseconds(static_cast<long long>(s * 1e6));
  while (!stop && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

}  // namespace

std::string FaultOptions::validate() const {
  if (!(checksum_error_rate >= 0 && checksum_error_rate <= 1))
    return "checksum rate must be in [0, 1]";
  if (!(drop_byte_rate >= 0 && drop_byte_rate <= 1)) return "drop rate must be in [0, 1]";
  if (hangup_after_scans < 0 || stall_after_scans < 0) return "hangup/stall counts must be >= 0";
  if (!(hangup_s >= 0 && hangup_s <= 60) || !(stall_s >= 0 && stall_s <= 60))
    return "hangup_s/stall_s must be in [0, 60] s";
  if (!(slow_reply_s >= 0 && slow_reply_s <= 10)) return "slow must be in [0, 10] s";
  return {};
}

bool FaultOptions::any() const {
  return checksum_error_rate > 0 || drop_byte_rate > 0 || hangup_after_scans > 0 ||
         slow_reply_s > 0 || stall_after_scans > 0;
}

FaultOptions parse_faults(std::string_view text, std::string* error) {
  FaultOptions f;
  const auto set = [&f](std::string_view name, double v) {
    if (name == "checksum")
      f.checksum_error_rate = v;
    else if (name == "drop")
      f.drop_byte_rate = v;
    else if (name == "hangup")
      f.hangup_after_scans = static_cast<int>(v);
    else if (name == "hangup_s")
      f.hangup_s = v;
    else if (name == "slow")
      f.slow_reply_s = v;
    else if (name == "stall")
      f.stall_after_scans = static_cast<int>(v);
    else if (name == "stall_s")
      f.stall_s = v;
    else
      return false;
    return true;
  };
  detail::parse_fault_list(text, "fault", "checksum, drop, hangup, hangup_s, slow, stall, stall_s",
                           set, error);
  if (error->empty()) *error = f.validate();
  return f;
}

std::string PtyEmulatorOptions::validate() const {
  if (!(scan_period_s >= 0.001 && scan_period_s <= 10))
    return "scan period must be in [1 ms, 10 s]";
  return faults.validate();
}

PtyEmulator::PtyEmulator(PtyEmulatorOptions options, RangeSource& ranges, UrgParameters urg,
                         UrgIdentity identity)
    : options_(std::move(options)),
      protocol_(std::move(urg), std::move(identity), ranges, options_.scan_period_s),
      rng_(options_.fault_seed) {
  require_valid(options_, "PtyEmulator");
  protocol_.set_boot_in_scip1(options_.boot_scip1);
}

PtyEmulator::~PtyEmulator() {
  close_pty();
  if (!options_.link.empty()) ::unlink(options_.link.c_str());
}

void PtyEmulator::open_pty() {
  const RawPty pty = open_raw_pty();
  const int m = pty.master, s = pty.slave;
  const std::string name = pty.slave_path;
  std::lock_guard<std::mutex> lock(mutex_);
  master_ = m;
  slave_ = s;
  slave_path_ = name;
  input_.clear();
  if (!options_.link.empty()) {
    const std::string tmp = options_.link + ".new";
    ::unlink(tmp.c_str());
    if (::symlink(name.c_str(), tmp.c_str()) != 0 ||
        ::rename(tmp.c_str(), options_.link.c_str()) != 0)
      throw osr::Error(options_.link + ": cannot link: " + std::strerror(errno));
  }
}

void PtyEmulator::close_pty() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!options_.link.empty() && master_ >= 0) ::unlink(options_.link.c_str());
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
  master_ = slave_ = -1;
}

std::string PtyEmulator::open() {
  open_pty();
  return options_.link.empty() ? slave_path() : options_.link;
}

std::string PtyEmulator::slave_path() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return slave_path_;
}

std::vector<LoggedScan> PtyEmulator::log() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return log_;
}

EmulatorCounters PtyEmulator::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}

void PtyEmulator::write_bytes(std::string_view bytes) {
  // A client that does not read for 200 ms loses the rest (as a USB device's buffer would).
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(200);
  while (!bytes.empty() && master_ >= 0) {
    const ssize_t w = ::write(master_, bytes.data(), bytes.size());
    if (w > 0) {
      bytes.remove_prefix(static_cast<std::size_t>(w));
      continue;
    }
    if (w < 0 && errno != EAGAIN && errno != EINTR) return;
    if (Clock::now() >= deadline) return;
    pollfd p{master_, POLLOUT, 0};
    ::poll(&p, 1, 10);
  }
}

std::string PtyEmulator::inject(const SentScan& s, bool* faulted) {
  std::string bytes = s.bytes;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  *faulted = false;
  if (options_.faults.checksum_error_rate > 0 && u(rng_) < options_.faults.checksum_error_rate) {
    // Change the sum character of one data line (the line after the timestamp or later).
    std::vector<std::size_t> sums;
    int line = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i)
      if (bytes[i] == '\n') {
        if (line >= 3 && i > 0 && bytes[i - 1] != '\n') sums.push_back(i - 1);
        ++line;
      }
    if (!sums.empty()) {
      const std::size_t at =
          sums[std::uniform_int_distribution<std::size_t>(0, sums.size() - 1)(rng_)];
      bytes[at] = static_cast<char>(0x30 + ((bytes[at] - 0x30 + 1) & 0x3F));
      *faulted = true;
      ++counters_.checksum_faults;
    }
  }
  if (options_.faults.drop_byte_rate > 0 && u(rng_) < options_.faults.drop_byte_rate) {
    bytes.erase(std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(rng_), 1);
    *faulted = true;
    ++counters_.dropped_bytes;
  }
  return bytes;
}

// One run(): the time since power-up and the fault counters, with a stage per step of the
// serving loop.
struct PtyEmulator::Server {
  PtyEmulator& emulator;
  const std::atomic<bool>& stop;
  const Clock::time_point t0 = Clock::now();
  int since_hangup = 0, since_stall = 0;  // frames sent since the last hangup / stall
  double stalled_until = -1.0;            // frames due before this time are never sent

  // Seconds since run() began.
  double now_s() const { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  // Unplugged: after hangup_s a fresh pty, powered on; false when stopped meanwhile.
  bool replug() const {
    sleep_s(emulator.options_.faults.hangup_s, stop);
    if (stop) return false;
    emulator.open_pty();
    emulator.protocol_.power_on(now_s());
    return true;
  }

  // Waits for input until the next frame is due (20 ms at most); what came goes to input_.
  void read_input() const {
    const double wait = std::min(0.02, std::max(0.0, emulator.protocol_.next_due_s() - now_s()));
    pollfd p{emulator.master_, POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::ceil(wait * 1000.0)));
    if (n > 0 && (p.revents & POLLIN)) {
      char buffer[1024];
      const ssize_t r = ::read(emulator.master_, buffer, sizeof buffer);
      if (r > 0) emulator.input_.append(buffer, static_cast<std::size_t>(r));
    }
  }

  // Answers each whole command line in input_ (slowly with the slow fault); garbage without a
  // terminator is dropped past 4096 bytes.
  void answer_commands() const {
    std::string& input = emulator.input_;
    // Commands end with LF, CR or CR+LF; an empty line is ignored.
    std::size_t end;
    while ((end = input.find_first_of("\r\n")) != std::string::npos) {
      const std::string line = input.substr(0, end);
      input.erase(0, end + 1);
      if (line.empty()) continue;
      {
        std::lock_guard<std::mutex> lock(emulator.mutex_);
        ++emulator.counters_.commands;
      }
      const std::string reply = emulator.protocol_.handle(line, now_s());
      if (emulator.options_.faults.slow_reply_s > 0)
        sleep_s(emulator.options_.faults.slow_reply_s, stop);
      emulator.write_bytes(reply);
    }
    if (input.size() > 4096) input.clear();  // garbage without a terminator
  }

  // Sends the MD/MS frames due, with faults injected and logged; a stall silences the next
  // stall_s, a hangup closes the pty (and ends this round).
  void send_due_frames() {
    const FaultOptions& faults = emulator.options_.faults;
    for (const SentScan& s : emulator.protocol_.due_frames(now_s())) {
      if (now_s() < stalled_until) continue;  // hung: these scans are never sent
      bool faulted = false;
      std::string bytes;
      {
        std::lock_guard<std::mutex> lock(emulator.mutex_);
        bytes = emulator.inject(s, &faulted);
        ++emulator.counters_.frames;
        if (emulator.log_.size() < emulator.options_.max_log) emulator.log_.push_back({s, faulted});
      }
      emulator.write_bytes(bytes);
      if (faults.stall_after_scans > 0 && ++since_stall >= faults.stall_after_scans) {
        since_stall = 0;
        stalled_until = now_s() + faults.stall_s;
        std::lock_guard<std::mutex> lock(emulator.mutex_);
        ++emulator.counters_.stalls;
      }
      if (faults.hangup_after_scans > 0 && ++since_hangup >= faults.hangup_after_scans) {
        since_hangup = 0;
        emulator.close_pty();
        std::lock_guard<std::mutex> lock(emulator.mutex_);
        ++emulator.counters_.hangups;
        break;
      }
    }
  }
};

void PtyEmulator::run(const std::atomic<bool>& stop) {
  Server server{*this, stop};
  protocol_.power_on(server.now_s());
  while (!stop) {
    if (master_ < 0) {  // unplugged: come back after hangup_s
      if (!server.replug()) break;
      continue;
    }
    server.read_input();
    server.answer_commands();
    server.send_due_frames();
  }
}

}  // namespace osr::urg_emulator
