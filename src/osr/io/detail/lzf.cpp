#include "osr/io/detail/lzf.hpp"

#include <algorithm>
#include <array>

namespace osr::io::detail {

namespace {
constexpr std::size_t kMaxLiteral = 32;
constexpr std::size_t kMaxOffset = 1 << 13;
constexpr std::size_t kMaxMatch = 7 + 255 + 2;
constexpr int kHashBits = 14;

std::uint32_t hash3(const std::uint8_t* p) {
  const std::uint32_t v = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
  return (v * 2654435761u) >> (32 - kHashBits);
}
}  // namespace

std::vector<std::uint8_t> lzf_compress(const std::vector<std::uint8_t>& in) {
  std::vector<std::uint8_t> out;
  out.reserve(in.size() / 2 + 16);
  std::vector<std::int64_t> table(std::size_t{1} << kHashBits, -1);
  std::size_t literal_start = 0;
  auto flush_literals = [&](std::size_t end) {
    while (literal_start < end) {
      const std::size_t n = std::min(kMaxLiteral, end - literal_start);
      out.push_back(static_cast<std::uint8_t>(n - 1));
      out.insert(out.end(), in.begin() + static_cast<std::ptrdiff_t>(literal_start),
                 in.begin() + static_cast<std::ptrdiff_t>(literal_start + n));
      literal_start += n;
    }
  };
  std::size_t i = 0;
  while (i + 2 < in.size()) {
    const std::uint32_t h = hash3(&in[i]);
    const std::int64_t ref = table[h];
    table[h] = static_cast<std::int64_t>(i);
    if (ref >= 0 && i - static_cast<std::size_t>(ref) <= kMaxOffset &&
        std::equal(in.begin() + ref, in.begin() + ref + 3,
                   in.begin() + static_cast<std::ptrdiff_t>(i))) {
      const std::size_t r = static_cast<std::size_t>(ref);
      const std::size_t max_len = std::min(kMaxMatch, in.size() - i);
      std::size_t len = 3;
      while (len < max_len && in[r + len] == in[i + len]) ++len;
      flush_literals(i);
      const std::size_t offset = i - r - 1;
      const std::size_t l = len - 2;
      if (l < 7) {
        out.push_back(static_cast<std::uint8_t>((l << 5) | (offset >> 8)));
      } else {
        out.push_back(static_cast<std::uint8_t>((7 << 5) | (offset >> 8)));
        out.push_back(static_cast<std::uint8_t>(l - 7));
      }
      out.push_back(static_cast<std::uint8_t>(offset & 0xff));
      i += len;
      literal_start = i;
      continue;
    }
    ++i;
  }
  flush_literals(in.size());
  return out;
}

std::optional<std::vector<std::uint8_t>> lzf_decompress(const std::uint8_t* in, std::size_t size,
                                                        std::size_t expected_size) {
  std::vector<std::uint8_t> out;
  out.reserve(expected_size);
  std::size_t ip = 0;
  while (ip < size) {
    const std::size_t ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t n = ctrl + 1;
      if (ip + n > size || out.size() + n > expected_size) return std::nullopt;
      out.insert(out.end(), in + ip, in + ip + n);
      ip += n;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= size) return std::nullopt;
      len += in[ip++];
    }
    len += 2;
    if (ip >= size) return std::nullopt;
    const std::size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
    if (back > out.size() || out.size() + len > expected_size) return std::nullopt;
    const std::size_t from = out.size() - back;
    for (std::size_t k = 0; k < len; ++k) out.push_back(out[from + k]);  // may overlap
  }
  if (out.size() != expected_size) return std::nullopt;
  return out;
}

}  // namespace osr::io::detail
