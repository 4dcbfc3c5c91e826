#pragma once
// The memory figure beside the timings of `osr bench` and `osr detect --json`.

namespace osr::eval {

// Peak resident memory of this process so far (VmHWM of /proc/self/status), MiB; 0 when
// unknown.
double peak_memory_mib();

}  // namespace osr::eval
