#include "osr/io/eigen_model_file.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {

static_assert(std::endian::native == std::endian::little, "the model file is little-endian");

namespace {

constexpr char kEigenMagic[8] = {'O', 'S', 'R', 'E', 'I', 'G', 'E', 'N'};
constexpr std::uint32_t kMaxSide = 4096;
constexpr std::uint32_t kMaxTemplates = 1u << 20;

// FNV-1a 64: offset basis 14695981039346656037, prime 1099511628211. Files written before
// issue 18 used a basis one digit short (1469598103934665603); they are still read.
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ull;
constexpr std::uint64_t kOldFnvOffsetBasis = 1469598103934665603ull;

std::uint64_t fnv1a(const char* data, size_t n, std::uint64_t basis = kFnvOffsetBasis) {
  std::uint64_t h = basis;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

template <typename T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
void put_all(std::string& out, const std::vector<T>& v) {
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& file) : bytes_(bytes), file_(file) {}
  template <typename T>
  T get(const char* key) {
    T v;
    need(sizeof v, key);
    std::memcpy(&v, bytes_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  template <typename T>
  std::vector<T> get_all(size_t count, const char* key) {
    need(count * sizeof(T), key);
    std::vector<T> v(count);
    std::memcpy(v.data(), bytes_.data() + pos_, count * sizeof(T));
    pos_ += count * sizeof(T);
    return v;
  }
  size_t pos() const { return pos_; }

 private:
  void need(size_t n, const char* key) {
    if (bytes_.size() - pos_ < n)
      throw InputError(file_, key, "file ends early (truncated model file)");
  }
  const std::string& bytes_;
  const std::string& file_;
  size_t pos_ = 0;
};

// A checksum guards against corruption, not against a writer that stored NaN: every number
// must be finite, the singular values ≥ 0 and the cumulative proportions in [0, 1].
void check_values(const vision::EigenModel& m, const std::string& file) {
  const auto finite = [&](const auto& values, const char* key) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw InputError(file, key, "value " + std::to_string(i) + " is not a finite number");
  };
  finite(m.singular_values, "singular_values");
  finite(m.cumulative_d, "cumulative_d");
  finite(m.cumulative_energy, "cumulative_energy");
  finite(m.basis, "basis");
  finite(m.template_coefficients, "coefficients");
  finite(m.template_boxes, "template_boxes");
  for (double d : m.singular_values)
    if (d < 0) throw InputError(file, "singular_values", "expected values ≥ 0");
  for (const auto* c : {&m.cumulative_d, &m.cumulative_energy})
    for (double v : *c)
      if (v < 0 || v > 1 + 1e-6)
        throw InputError(file, c == &m.cumulative_d ? "cumulative_d" : "cumulative_energy",
                         "expected proportions in [0, 1]");
}

}  // namespace

std::string encode_eigen_model(const vision::EigenModel& m) {
  std::string out;
  out.append(kEigenMagic, sizeof kEigenMagic);
  put(out, static_cast<std::uint32_t>(kEigenModelVersion));
  for (int v : {m.width, m.height, m.k, m.templates, m.rank(), static_cast<int>(m.normalisation)})
    put(out, static_cast<std::uint32_t>(v));
  put_all(out, m.singular_values);
  put_all(out, m.cumulative_d);
  put_all(out, m.cumulative_energy);
  put_all(out, m.basis);
  put_all(out, m.template_coefficients);
  put_all(out, m.template_boxes);
  put(out, fnv1a(out.data(), out.size()));
  return out;
}

vision::EigenModel decode_eigen_model(const std::string& bytes, const std::string& file) {
  if (bytes.size() < sizeof kEigenMagic || std::memcmp(bytes.data(), kEigenMagic, sizeof kEigenMagic) != 0)
    throw InputError(file, "", "not an osr eigenspace model (no OSREIGEN header)");
  Reader r(bytes, file);
  r.get_all<char>(sizeof kEigenMagic, "magic");
  const auto version = r.get<std::uint32_t>("version");
  // Version 1 had no template boxes: read as whole-window boxes.
  if (version != kEigenModelVersion && version != 1)
    throw InputError(file, "version",
                     "model format version " + std::to_string(version) + ", this osr reads 1 … " +
                         std::to_string(kEigenModelVersion));
  const auto width = r.get<std::uint32_t>("width");
  const auto height = r.get<std::uint32_t>("height");
  const auto k = r.get<std::uint32_t>("K");
  const auto templates = r.get<std::uint32_t>("templates");
  const auto rank = r.get<std::uint32_t>("rank");
  const auto norm = r.get<std::uint32_t>("normalisation");
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw InputError(file, "width/height", "template size out of range 1 … 4096");
  if (templates < 1 || templates > kMaxTemplates)
    throw InputError(file, "templates", "template count out of range");
  if (rank > templates || k > rank)
    throw InputError(file, "K", "K ≤ rank ≤ templates does not hold");
  if (norm != static_cast<std::uint32_t>(vision::Normalisation::kZeroMeanUnitNorm))
    throw InputError(file, "normalisation", "unknown normalisation " + std::to_string(norm));
  const size_t n = static_cast<size_t>(width) * height;
  const size_t expected = 36 + 3 * 8 * static_cast<size_t>(rank) + 4 * (k + 1) * n +
                          4 * static_cast<size_t>(templates) * (k + 1) +
                          (version >= 2 ? 16 * static_cast<size_t>(templates) : 0) + 8;
  if (bytes.size() != expected)
    throw InputError(file, "",
                     bytes.size() < expected ? "file ends early (truncated model file)"
                                             : "file is longer than its header says");
  vision::EigenModel m;
  m.width = static_cast<int>(width);
  m.height = static_cast<int>(height);
  m.k = static_cast<int>(k);
  m.templates = static_cast<int>(templates);
  m.normalisation = vision::Normalisation::kZeroMeanUnitNorm;
  m.singular_values = r.get_all<double>(rank, "singular_values");
  m.cumulative_d = r.get_all<double>(rank, "cumulative_d");
  m.cumulative_energy = r.get_all<double>(rank, "cumulative_energy");
  m.basis = r.get_all<float>((k + 1) * n, "basis");
  m.template_coefficients =
      r.get_all<float>(static_cast<size_t>(templates) * (k + 1), "coefficients");
  if (version >= 2) {
    m.template_boxes = r.get_all<float>(static_cast<size_t>(templates) * 4, "template_boxes");
  } else {
    for (std::uint32_t l = 0; l < templates; ++l)
      m.template_boxes.insert(m.template_boxes.end(),
                              {0.0f, 0.0f, static_cast<float>(width), static_cast<float>(height)});
  }
  const size_t body = r.pos();
  const auto hash = r.get<std::uint64_t>("checksum");
  if (hash != fnv1a(bytes.data(), body) && hash != fnv1a(bytes.data(), body, kOldFnvOffsetBasis))
    throw InputError(file, "checksum", "model file is corrupt (checksum mismatch)");
  check_values(m, file);
  if (const std::string bad = m.validate(); !bad.empty()) throw InputError(file, "", bad);
  return m;
}

void write_eigen_model(const vision::EigenModel& model, const std::string& path) {
  if (const std::string bad = model.validate(); !bad.empty()) throw InputError(path, "", bad);
  const std::string bytes = encode_eigen_model(model);
  write_file_atomically(path, bytes);
}

vision::EigenModel read_eigen_model(const std::string& path) {
  return decode_eigen_model(read_regular_file(path, kMaxModelBytes, "model"), path);
}

}  // namespace osr::io
