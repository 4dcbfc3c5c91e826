#pragma once
// What the hardware head throws when a device cannot go on (a motor board that stopped
// answering, a camera that cannot be re-opened, the LRF gone for good), and the faults it
// rode out, as values for the run's report.

#include <string>

#include "osr/core/error.hpp"

namespace osr::head {

enum class FaultSource { kMotor, kCamera, kLrf };
const char* to_string(FaultSource source);

// One fault as reported: which device, what happened, and whether the head got past it.
struct FaultReport {
  FaultSource source = FaultSource::kMotor;
  std::string detail;
  bool recovered = true;
};

class HardwareFault : public osr::Error {
 public:
  HardwareFault(FaultSource source, const std::string& what)
      : osr::Error(std::string(to_string(source)) + ": " + what), source_(source) {}
  FaultSource source() const { return source_; }

 private:
  FaultSource source_;
};

// A camera at the end of its recording (a video file or an image folder): the end of the
// input, not a fault.
class EndOfInput : public osr::Error {
 public:
  using osr::Error::Error;
};

}  // namespace osr::head
