#pragma once
// JPEG and PNG files decoded once by libjpeg / libpng with our own error handlers, before
// OpenCV reads them: a decoder warning (a truncated JPEG, corrupt entropy data, a bad CRC) is
// our error, one line naming the file, and nothing of the decoders' own reaches stderr.

#include <string>

namespace osr::io::detail {

// The largest image read: 2^28 pixels (16384 × 16384).
inline constexpr unsigned long long kMaxImagePixels = 1ull << 28;

// True when the bytes start with the JPEG (FF D8 FF) or PNG signature.
bool looks_like_jpeg(const std::string& bytes);
bool looks_like_png(const std::string& bytes);

// Throw InputError(path, "", "not a readable JPEG/PNG image (…)") on any error or warning of
// the decoder, or an image of more than kMaxImagePixels.
void check_jpeg(const std::string& bytes, const std::string& path);
void check_png(const std::string& bytes, const std::string& path);

}  // namespace osr::io::detail
