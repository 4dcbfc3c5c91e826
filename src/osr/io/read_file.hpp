#pragma once
// The one way io reads a whole file: regular files only, at most a per-format number of
// bytes. A FIFO, a folder or a device (/dev/zero) is refused at once, without blocking or
// reading from it; a file larger than its format allows is refused before it is read.

#include <cstdint>
#include <string>

namespace osr::io {

// Per-format upper bounds, far above any real file of the kind.
inline constexpr std::uintmax_t kMaxConfigBytes = std::uintmax_t{1} << 20;       // YAML, 1 MiB
inline constexpr std::uintmax_t kMaxAnnotationBytes = std::uintmax_t{16} << 20;  // VOC, JSON
inline constexpr std::uintmax_t kMaxScanRawBytes = std::uintmax_t{512} << 20;
inline constexpr std::uintmax_t kMaxImageBytes = std::uintmax_t{512} << 20;
inline constexpr std::uintmax_t kMaxCloudBytes = std::uintmax_t{4} << 30;  // PCD
inline constexpr std::uintmax_t kMaxModelBytes = std::uintmax_t{2} << 30;

// The bytes of `path`. Throws InputError(path, "", why): no such file, a folder, not a
// regular file (FIFO, device, socket), larger than `max_bytes` ("a `what` file is at most
// …"), or a read error.
std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes,
                              const std::string& what);

// Throws as read_regular_file does, without reading: for readers (OpenCV) that open the
// file themselves.
void check_regular_file(const std::string& path, std::uintmax_t max_bytes, const std::string& what);

}  // namespace osr::io
