#include "osr/lrf/scan_queue.hpp"

namespace osr::lrf {

void ScanQueue::push(Scan scan) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    if (scans_.size() >= capacity_) {
      scans_.pop_front();
      ++dropped_;
    }
    scans_.push_back(std::move(scan));
  }
  ready_.notify_one();
}

std::optional<Scan> ScanQueue::pop(std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [this] { return !scans_.empty() || closed_; })) return {};
  if (scans_.empty()) return {};
  Scan s = std::move(scans_.front());
  scans_.pop_front();
  return s;
}

void ScanQueue::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  ready_.notify_all();
}

std::size_t ScanQueue::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return scans_.size();
}

std::size_t ScanQueue::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

}  // namespace osr::lrf
