// libFuzzer target: io's robot_config reader on arbitrary bytes (see fuzz_targets.hpp,
// docs/fuzzing.md).

#include "osr/io/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return osr::io::fuzz::robot_config(data, size);
}
