#pragma once
// One entry point a reader, fed arbitrary bytes: the libFuzzer targets (`*_fuzzer.cpp`, preset
// `fuzz`) call them, and io_test replays their seeds and mutations of them in every build.
// Each returns 0; anything but io::InputError escaping, a crash, a leak or a result that breaks
// the reader's promises (std::abort) is a finding.

#include <cstddef>
#include <cstdint>

namespace osr::io::fuzz {

int pcd(const std::uint8_t* data, std::size_t size);
int ply(const std::uint8_t* data, std::size_t size);
int scan_raw(const std::uint8_t* data, std::size_t size);
int head_config(const std::uint8_t* data, std::size_t size);
int robot_config(const std::uint8_t* data, std::size_t size);
// The first byte picks whether the trailing checksum is recomputed, so that the fuzzer gets
// past it to the sizes and values.
int eigen_model(const std::uint8_t* data, std::size_t size);
int voc_annotation(const std::uint8_t* data, std::size_t size);
int templates_json(const std::uint8_t* data, std::size_t size);

}  // namespace osr::io::fuzz
