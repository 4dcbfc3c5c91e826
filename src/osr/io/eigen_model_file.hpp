#pragma once
// The eigenspace model file (`osr train --out`, `osr detect --model`): versioned binary,
// little-endian, with a small header checked on load.
//
//   offset  size   field
//   0       8      magic "OSREIGEN"
//   8       4      u32 format version (2; version 1 files, without the boxes, are read too)
//   12      4      u32 template width s        16  u32 template height r
//   20      4      u32 K                        24  u32 L (templates)
//   28      4      u32 rank of Q                32  u32 normalisation (1 = zero-mean, unit norm)
//   36      8·rank f64 singular values d_1 … d_rank
//           8·rank f64 μ(K) of Eq. 15 (sums of d), K = 1 … rank
//           8·rank f64 the same with d² (energy)
//           4·(K+1)·r·s  f32 eigen-images u_0 … u_K, scan-line order
//           4·L·(K+1)    f32 training templates' coefficients
//           4·L·4        f32 each template's object box x, y, w, h (version ≥ 2)
//   end−8   8      u64 FNV-1a 64 hash of every byte before it (offset basis
//                  14695981039346656037, prime 1099511628211)
//
// Files written before issue 18 carry the hash with a wrong offset basis (1469598103934665603,
// one digit short); they are still read. Every value is checked finite on load.
//
// A truncated, foreign or corrupt file gives io::InputError, never a crash.

#include <string>

#include "osr/vision/eigen_model.hpp"

namespace osr::io {

inline constexpr unsigned kEigenModelVersion = 2;  // 2: template boxes (1 is still read)

// Writes atomically (a temporary beside the file, then rename): a failed write leaves any
// existing file as it was. Throws InputError when the file cannot be written.
void write_eigen_model(const vision::EigenModel& model, const std::string& path);

// Throws InputError naming the file and what is wrong.
vision::EigenModel read_eigen_model(const std::string& path);

// The same on bytes already in memory (`file` names them in errors).
std::string encode_eigen_model(const vision::EigenModel& model);
vision::EigenModel decode_eigen_model(const std::string& bytes, const std::string& file);

}  // namespace osr::io
