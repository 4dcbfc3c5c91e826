#pragma once
// A bounded, thread-safe queue of scans between the driver's streaming thread and a consumer:
// `UrgDriver::stream(request, 0, [&](const Scan& s) { queue.push(s); return !stopping; })` on
// one thread, `queue.pop(timeout)` on another. When full, the oldest scan is dropped (and
// counted): a slow consumer gets the latest scans, the driver never blocks.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "osr/lrf/scan.hpp"

namespace osr::lrf {

class ScanQueue {
 public:
  explicit ScanQueue(std::size_t capacity = 16) : capacity_(capacity < 1 ? 1 : capacity) {}

  // Adds a scan; drops the oldest when full.
  void push(Scan scan);
  // The oldest scan, waiting up to `timeout`; nullopt on timeout or after close() when empty.
  std::optional<Scan> pop(std::chrono::milliseconds timeout);
  // Wakes every waiting pop(); later pushes are ignored.
  void close();

  std::size_t size() const;
  std::size_t dropped() const;

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Scan> scans_;
  std::size_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace osr::lrf
