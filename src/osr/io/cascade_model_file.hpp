#pragma once
// The litter cascade's model file (`osr train --method cascade --out`, `osr detect --model`):
//
//   offset  size   field
//   0       8      magic "OSRCASCD"
//   8       4      u32 format version (1)
//   12      8      u64 n: length of the body
//   20      n      body: JSON {"method": "cascade", the proposal and cascade options, the
//                  verifier's options, "trained_on", "verifier": the forest as OpenCV YAML}
//                  (an SVM verifier: "classifier" and its SVM options among the verifier's
//                  options, and the SVMs as OpenCV YAML; without "classifier", a forest)
//   20+n    8      u64 FNV-1a hash of every byte before it
//
// A truncated, foreign or corrupt file, or one of another method (an eigenspace model), gives
// io::InputError naming the file and what is wrong, never a crash.

#include <string>

#include "osr/vision/litter_cascade.hpp"

namespace osr::io {

inline constexpr unsigned kCascadeModelVersion = 1;

// Which method a model file holds, from its magic: "eigenspace", "cascade" or "" (neither).
// Throws InputError when the file cannot be read.
std::string model_file_method(const std::string& path);

// Writes atomically (a temporary beside the file, then rename).
void write_cascade_model(const vision::LitterCascadeModel& model, const std::string& path);
vision::LitterCascadeModel read_cascade_model(const std::string& path);

std::string encode_cascade_model(const vision::LitterCascadeModel& model);
vision::LitterCascadeModel decode_cascade_model(const std::string& bytes, const std::string& file);

}  // namespace osr::io
