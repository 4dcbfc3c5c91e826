#pragma once
// The LZF codec of Marc Lehmann's liblzf, which PCL uses for `DATA binary_compressed`.
// Stream format: a control byte c; c < 32 starts a run of c + 1 literal bytes; otherwise
// the length is (c >> 5) (+ the next byte when it is 7) + 2 and the back-reference offset
// is ((c & 31) << 8 | next byte) + 1 bytes before the output position.

#include <cstdint>
#include <optional>
#include <vector>

namespace osr::io::detail {

// Compresses `in`; any output is valid LZF that lzf_decompress (and liblzf) restores.
std::vector<std::uint8_t> lzf_compress(const std::vector<std::uint8_t>& in);

// Restores exactly `expected_size` bytes, or nullopt when the stream is malformed, ends
// early, points before its start, or does not decode to exactly that size.
std::optional<std::vector<std::uint8_t>> lzf_decompress(const std::uint8_t* in, std::size_t size,
                                                        std::size_t expected_size);

}  // namespace osr::io::detail
