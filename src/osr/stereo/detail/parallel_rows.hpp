#pragma once
// Splits rows [0, n) into `threads` contiguous bands, one std::thread each (the caller's thread
// runs the first band), so the matcher uses both cores without OpenCV's global thread pool.

#include <algorithm>
#include <thread>
#include <vector>

namespace osr::stereo::detail {

// Calls body(begin, end) once per band; returns when all bands are done.
template <typename Body>
void parallel_bands(int n, int threads, const Body& body) {
  const int bands = std::clamp(threads, 1, std::max(1, n));
  if (bands == 1) {
    body(0, n);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(bands - 1));
  for (int b = 1; b < bands; ++b)
    workers.emplace_back([&, b] { body(n * b / bands, n * (b + 1) / bands); });
  body(0, n / bands);
  for (auto& w : workers) w.join();
}

}  // namespace osr::stereo::detail
