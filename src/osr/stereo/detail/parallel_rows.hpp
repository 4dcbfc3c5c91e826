#pragma once
// Splits rows [0, n) into chunks of `chunk` rows that `threads` std::threads (the caller's
// thread among them) take in turn from a shared counter, so the matcher uses both cores
// without OpenCV's global thread pool, and a thread the scheduler holds back leaves its share
// to the others instead of the whole call waiting for its fixed band.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

namespace osr::stereo::detail {

// Calls body(worker, begin, end) once per chunk, worker ∈ [0, threads) naming the thread (for
// its own scratch memory), chunks in increasing order per thread; returns when every chunk is
// done. The helper threads are detached: the call waits for the chunks, not for the threads, so
// a helper that the scheduler starts late (a loaded machine) costs nothing; it then finds no
// chunk left and ends without touching `body`.
template <typename Body>
void parallel_chunks(int n, int threads, int chunk, const Body& body) {
  chunk = std::max(1, chunk);
  const int chunks = (n + chunk - 1) / chunk;
  const int workers = std::clamp(threads, 1, std::max(1, chunks));
  struct Shared {
    std::atomic<int> next{0};
    int done = 0;  // chunks finished, under `mutex`
    std::mutex mutex;
    std::condition_variable finished;
  };
  const auto shared = std::make_shared<Shared>();
  // A chunk is claimed before it is counted as done, so `body` outlives every call of it.
  auto work = [n, chunk, chunks, &body](Shared& s, int worker) {
    for (int b = s.next.fetch_add(chunk); b < n; b = s.next.fetch_add(chunk)) {
      body(worker, b, std::min(n, b + chunk));
      std::lock_guard lock(s.mutex);
      if (++s.done == chunks) s.finished.notify_all();
    }
  };
  for (int t = 1; t < workers; ++t) std::thread([shared, work, t] { work(*shared, t); }).detach();
  work(*shared, 0);
  std::unique_lock lock(shared->mutex);
  shared->finished.wait(lock, [&] { return shared->done == chunks; });
}

}  // namespace osr::stereo::detail
