#include "osr/head/hardware_fault.hpp"

namespace osr::head {

const char* to_string(FaultSource source) {
  switch (source) {
    case FaultSource::kMotor:
      return "motor";
    case FaultSource::kCamera:
      return "camera";
    case FaultSource::kLrf:
      return "lrf";
  }
  return "device";
}

}  // namespace osr::head
