#pragma once
// Splits rows [0, n) into chunks of `chunk` rows that `threads` std::threads (the caller's
// thread among them) take in turn from a shared counter, so the matcher uses both cores
// without OpenCV's global thread pool, and a thread the scheduler holds back leaves its share
// to the other instead of the whole call waiting for its fixed band.

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace osr::stereo::detail {

// Calls body(worker, begin, end) once per chunk, worker ∈ [0, threads) naming the thread (for
// its own scratch memory), chunks in increasing order per thread; returns when all are done.
template <typename Body>
void parallel_chunks(int n, int threads, int chunk, const Body& body) {
  chunk = std::max(1, chunk);
  const int workers = std::clamp(threads, 1, std::max(1, (n + chunk - 1) / chunk));
  std::atomic<int> next{0};
  auto work = [&](int worker) {
    for (int b = next.fetch_add(chunk); b < n; b = next.fetch_add(chunk))
      body(worker, b, std::min(n, b + chunk));
  };
  if (workers == 1) {
    work(0);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers - 1));
  for (int t = 1; t < workers; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& t : pool) t.join();
}

}  // namespace osr::stereo::detail
