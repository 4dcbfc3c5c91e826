#include "osr/io/pcd.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/detail/checked_math.hpp"
#include "osr/io/detail/lzf.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {

namespace {

using detail::checked_add;
using detail::checked_mul;

// Bounds of a header's numbers, checked before any of them sizes a product or an allocation.
constexpr long long kMaxPoints = 200'000'000;
constexpr long long kMaxCount = 1 << 20;  // values of one field (PCL's largest: VFH, 308)
// |x|, |y|, |z| beyond this is no coordinate of a scene (a random or corrupt body).
constexpr double kMaxCoordinate = 1e6;
// LZF writes at most 264 bytes from a 3-byte back reference: no stream expands further.
constexpr std::uint64_t kMaxLzfExpansion = 88;

struct Field {
  std::string name;
  int size = 0;
  char type = 0;
  int count = 1;
  std::size_t offset = 0;  // byte offset in a binary record
};

struct Header {
  std::vector<Field> fields;
  std::optional<long long> width, height, points;  // as the header gives them
  std::string data;
  std::size_t data_start = 0;  // byte offset of the data after the DATA line
  std::uint64_t record_size = 0;
  std::uint64_t values_per_point = 0;                      // the sum of COUNT, for DATA ascii
  std::size_t n = 0;                                       // WIDTH × HEIGHT, checked
  std::optional<Eigen::Vector3d> viewpoint, floor_normal;  // VIEWPOINT, # floor_normal
};

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

long long to_integer(const std::string& text, const std::string& file, const std::string& key) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw InputError(file, key, "expected an integer, got '" + text + "'");
  }
  return v;
}

// The header's lines as they stand: the fields' names, width, height, points and the DATA
// line in `h`; the SIZE, TYPE and COUNT entries unchecked.
struct HeaderLines {
  Header h;
  std::vector<std::string> sizes, types, counts;
  bool have_fields = false;
};

// Reads the header's lines up to and including DATA; throws on an unknown or malformed line.
HeaderLines read_header_lines(const std::string& bytes, const std::string& file) {
  HeaderLines r;
  Header& h = r.h;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      const std::vector<std::string> words = split(line.substr(1));
      if (!words.empty() && words[0] == "floor_normal") {
        h.floor_normal = detail::parse_vector3(words, 1);
        if (!h.floor_normal || !(h.floor_normal->norm() > 0))
          throw InputError(file, "floor_normal", "expected three numbers, not all zero");
      }
      continue;
    }
    const std::vector<std::string> words = split(line);
    if (words.empty()) continue;
    const std::string& key = words[0];
    const std::vector<std::string> values(words.begin() + 1, words.end());
    if (key == "VERSION") {
      continue;
    } else if (key == "VIEWPOINT") {
      // tx ty tz qw qx qy qz: the sensor's pose; its position is what a measurement needs.
      // PCL's default (the origin) says nothing; a malformed line is ignored, as PCL does.
      if (values.size() == 7) {
        const auto t = detail::parse_vector3({words.begin(), words.begin() + 4}, 1);
        if (t && t->norm() > 0) h.viewpoint = t;
      }
    } else if (key == "FIELDS" || key == "COLUMNS") {
      for (const auto& v : values) h.fields.push_back(Field{v});
      r.have_fields = true;
    } else if (key == "SIZE") {
      r.sizes = values;
    } else if (key == "TYPE") {
      r.types = values;
    } else if (key == "COUNT") {
      r.counts = values;
    } else if (key == "WIDTH" && values.size() == 1) {
      h.width = to_integer(values[0], file, key);
    } else if (key == "HEIGHT" && values.size() == 1) {
      h.height = to_integer(values[0], file, key);
    } else if (key == "POINTS" && values.size() == 1) {
      h.points = to_integer(values[0], file, key);
    } else if (key == "DATA" && values.size() == 1) {
      h.data = values[0];
      h.data_start = std::min(pos, bytes.size());
      break;
    } else {
      throw InputError(file, key, "unknown or malformed PCD header line '" + line + "'");
    }
  }
  return r;
}

// Throws unless the header has DATA and FIELDS and one SIZE, TYPE and (if any) COUNT entry a
// field.
void check_field_lists(const HeaderLines& r, const std::string& file) {
  const Header& h = r.h;
  if (h.data.empty()) throw InputError(file, "DATA", "missing (not a PCD file, or header cut)");
  if (!r.have_fields || h.fields.empty()) throw InputError(file, "FIELDS", "missing");
  if (r.sizes.size() != h.fields.size()) {
    throw InputError(file, "SIZE",
                     "has " + std::to_string(r.sizes.size()) + " entries for " +
                         std::to_string(h.fields.size()) + " fields");
  }
  if (r.types.size() != h.fields.size()) {
    throw InputError(file, "TYPE",
                     "has " + std::to_string(r.types.size()) + " entries for " +
                         std::to_string(h.fields.size()) + " fields");
  }
  if (!r.counts.empty() && r.counts.size() != h.fields.size()) {
    throw InputError(file, "COUNT",
                     "has " + std::to_string(r.counts.size()) + " entries for " +
                         std::to_string(h.fields.size()) + " fields");
  }
}

// Each field's size, type (I, U or F) and count from the entries, its byte offset in a binary
// record, and the record's size; throws on an entry that is not one.
void lay_out_fields(HeaderLines& r, const std::string& file) {
  Header& h = r.h;
  std::uint64_t offset = 0, values = 0;
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    Field& f = h.fields[k];
    const long long size = to_integer(r.sizes[k], file, "SIZE");
    f.size = size >= 1 && size <= 8 ? static_cast<int>(size) : 0;
    if (r.types[k].size() != 1 || std::string("IUF").find(r.types[k][0]) == std::string::npos) {
      throw InputError(
          file, "TYPE",
          "unknown field type '" + r.types[k] + "' of field '" + f.name + "' (expected I, U or F)");
    }
    f.type = r.types[k][0];
    const bool size_ok = f.type == 'F' ? (f.size == 4 || f.size == 8)
                                       : (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
    if (!size_ok) {
      throw InputError(file, "SIZE",
                       "field '" + f.name + "' of type " + std::string(1, f.type) +
                           " cannot have size " + r.sizes[k] + " (expected 1, 2, 4 or 8)");
    }
    const long long count = r.counts.empty() ? 1 : to_integer(r.counts[k], file, "COUNT");
    if (count < 1 || count > kMaxCount)
      throw InputError(file, "COUNT",
                       "field '" + f.name + "' has count " + r.counts[k] + " (expected 1 … " +
                           std::to_string(kMaxCount) + ")");
    f.count = static_cast<int>(count);
    f.offset = offset;
    // size ≤ 8 and count ≤ 2^20 a field: the sums wrap only for absurdly many fields.
    const auto next = checked_add(offset, static_cast<std::uint64_t>(f.size) * f.count);
    const auto next_values = checked_add(values, static_cast<std::uint64_t>(f.count));
    if (!next || !next_values) throw InputError(file, "COUNT", "record size overflows");
    offset = *next;
    values = *next_values;
  }
  h.record_size = offset;
  h.values_per_point = values;
}

// HEIGHT (default 1) and POINTS (default WIDTH × HEIGHT) filled in; throws unless WIDTH,
// POINTS and the DATA encoding are sound.
void check_dimensions(Header& h, const std::string& file) {
  const std::string range = " (expected 0 … " + std::to_string(kMaxPoints) + ")";
  if (!h.width) throw InputError(file, "WIDTH", "missing");
  if (*h.width < 0 || *h.width > kMaxPoints)
    throw InputError(file, "WIDTH", std::to_string(*h.width) + " is out of range" + range);
  if (!h.height) h.height = 1;
  if (*h.height < 0 || *h.height > kMaxPoints)
    throw InputError(file, "HEIGHT", std::to_string(*h.height) + " is out of range" + range);
  if (h.points && (*h.points < 0 || *h.points > kMaxPoints))
    throw InputError(file, "POINTS", std::to_string(*h.points) + " is out of range" + range);
  // Both factors ≤ 2·10^8: the product fits a long long.
  const long long product = *h.width * *h.height;
  if (product > kMaxPoints)
    throw InputError(file, "WIDTH",
                     "WIDTH×HEIGHT = " + std::to_string(product) + " is too many points" + range);
  if (h.points && *h.points != product) {
    throw InputError(file, "POINTS",
                     std::to_string(*h.points) + " disagrees with WIDTH×HEIGHT = " +
                         std::to_string(*h.width) + "×" + std::to_string(*h.height));
  }
  h.points = product;
  h.n = static_cast<std::size_t>(product);
  if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed") {
    throw InputError(file, "DATA", "unknown encoding '" + h.data + "'");
  }
}

// The header, checked: lines, field lists, field layout, dimensions.
Header parse_header(const std::string& bytes, const std::string& file) {
  HeaderLines r = read_header_lines(bytes, file);
  check_field_lists(r, file);
  lay_out_fields(r, file);
  check_dimensions(r.h, file);
  return r.h;
}

double read_binary_value(const std::uint8_t* p, const Field& f) {
  auto get = [p]<typename T>(T) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  switch (f.type) {
    case 'F':
      return f.size == 4 ? get(float{}) : get(double{});
    case 'U':
      switch (f.size) {
        case 1:
          return get(std::uint8_t{});
        case 2:
          return get(std::uint16_t{});
        case 4:
          return get(std::uint32_t{});
        default:
          return get(std::uint64_t{});
      }
    default:
      switch (f.size) {
        case 1:
          return get(std::int8_t{});
        case 2:
          return get(std::int16_t{});
        case 4:
          return get(std::int32_t{});
        default:
          return get(std::int64_t{});
      }
  }
}

int field_index(const Header& h, const std::string& name) {
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    if (h.fields[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

std::uint32_t to_label(double v) {
  return std::isfinite(v) && v >= 0 && v <= std::numeric_limits<std::uint32_t>::max()
             ? static_cast<std::uint32_t>(v)
             : 0u;
}

// The indices of the fields a grid is read from: x, y, z (type F), label and the normals
// (-1 if none).
struct GridFields {
  int x = -1, y = -1, z = -1, label = -1;
  int nx = -1, ny = -1, nz = -1;
  bool normals() const { return nx >= 0 && ny >= 0 && nz >= 0; }
};

GridFields grid_fields(const Header& h, const std::string& file) {
  GridFields g{field_index(h, "x"), field_index(h, "y"), field_index(h, "z"),
               field_index(h, "label")};
  if (g.x < 0 || g.y < 0 || g.z < 0) throw InputError(file, "FIELDS", "needs x, y and z");
  for (int k : {g.x, g.y, g.z}) {
    if (h.fields[k].type != 'F') {
      throw InputError(file, "TYPE", "field '" + h.fields[k].name + "' must be of type F");
    }
  }
  g.nx = field_index(h, "normal_x"), g.ny = field_index(h, "normal_y");
  g.nz = field_index(h, "normal_z");
  for (int k : {g.nx, g.ny, g.nz}) {
    if (k >= 0 && h.fields[k].type != 'F') g.nx = g.ny = g.nz = -1;  // not normals we know
  }
  return g;
}

// The point's normal from three values (NaN stays NaN: no normal there).
Eigen::Vector3f to_normal(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

// DATA ascii: one point per non-empty line, its values in the fields' order (a field of count
// c takes c values, the first is read). Throws on a missing line, a wrong count or a
// non-number.
void read_ascii_points(const std::string& bytes, const Header& h, const GridFields& g,
                       PointGrid& grid, std::vector<Eigen::Vector3f>& normals,
                       const std::string& file) {
  const std::size_t n = grid.size();
  std::size_t pos = h.data_start;
  const std::uint64_t values_per_point = h.values_per_point;
  for (std::size_t p = 0; p < n; ++p) {
    std::size_t eol;
    std::string line;
    do {
      if (pos >= bytes.size()) {
        throw InputError(
            file, "DATA",
            "truncated: " + std::to_string(p) + " of " + std::to_string(n) + " points present");
      }
      eol = bytes.find('\n', pos);
      if (eol == std::string::npos) eol = bytes.size();
      line = bytes.substr(pos, eol - pos);
      pos = eol + 1;
    } while (line.find_first_not_of(" \t\r") == std::string::npos);
    const std::vector<std::string> words = split(line);
    if (words.size() != values_per_point) {
      throw InputError(file, "DATA",
                       "point " + std::to_string(p) + " has " + std::to_string(words.size()) +
                           " values, expected " + std::to_string(values_per_point));
    }
    auto value = [&](int field) {
      std::size_t first = 0;
      for (int k = 0; k < field; ++k) first += h.fields[k].count;
      const std::string& w = words[first];
      char* end = nullptr;
      const double v = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0') {
        throw InputError(file, "DATA",
                         "point " + std::to_string(p) + ": '" + w + "' is not a number");
      }
      return v;
    };
    grid.points[p] = Eigen::Vector3f(static_cast<float>(value(g.x)), static_cast<float>(value(g.y)),
                                     static_cast<float>(value(g.z)));
    if (g.label >= 0) grid.labels[p] = to_label(value(g.label));
    if (g.normals()) normals[p] = to_normal(value(g.nx), value(g.ny), value(g.nz));
  }
}

// The bytes the points need after the DATA line, checked (with checked products) before
// the grid is made, so that a short file declaring many points allocates nothing: binary,
// n records; ascii, at least two characters a value; binary_compressed, the sizes, the
// compressed bytes and an uncompressed size that n records need and LZF can reach.
void check_data_length(const std::string& bytes, const Header& h, const std::string& file) {
  const std::uint64_t have = bytes.size() - h.data_start;
  const auto records = checked_mul(h.n, h.record_size);
  if (!records) throw InputError(file, "COUNT", "COUNT×SIZE×POINTS overflows");
  if (h.data == "binary") {
    if (have < *records)
      throw InputError(file, "DATA",
                       "truncated binary data: " + std::to_string(have) + " bytes for " +
                           std::to_string(*records));
  } else if (h.data == "ascii") {
    const auto least = checked_mul(h.n, checked_mul(h.values_per_point, 2).value_or(~0ull));
    if (!least || have + 1 < *least)
      throw InputError(file, "DATA",
                       "truncated: " + std::to_string(have) + " bytes cannot hold " +
                           std::to_string(h.n) + " points of " +
                           std::to_string(h.values_per_point) + " values");
  } else {
    if (have < 8) throw InputError(file, "DATA", "truncated: no compressed sizes");
    std::uint32_t compressed = 0, uncompressed = 0;
    std::memcpy(&compressed, bytes.data() + h.data_start, 4);
    std::memcpy(&uncompressed, bytes.data() + h.data_start + 4, 4);
    if (uncompressed != *records)
      throw InputError(file, "DATA",
                       "uncompressed size " + std::to_string(uncompressed) +
                           " disagrees with the header's " + std::to_string(*records) + " bytes");
    if (have - 8 < compressed)
      throw InputError(file, "DATA",
                       "truncated compressed data: " + std::to_string(have - 8) + " bytes for " +
                           std::to_string(compressed));
    if (uncompressed > kMaxLzfExpansion * std::uint64_t{compressed} + 8)
      throw InputError(file, "DATA",
                       std::to_string(compressed) + " compressed bytes cannot hold " +
                           std::to_string(uncompressed) + " (corrupt LZF sizes)");
  }
}

// DATA binary: one record of record_size bytes a point (length checked by check_data_length).
void read_binary_points(const std::string& bytes, const Header& h, const GridFields& g,
                        PointGrid& grid, std::vector<Eigen::Vector3f>& normals) {
  const std::size_t n = grid.size();
  const auto* base = reinterpret_cast<const std::uint8_t*>(bytes.data()) + h.data_start;
  const auto value = [&](const std::uint8_t* rec, int k) {
    return read_binary_value(rec + h.fields[k].offset, h.fields[k]);
  };
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint8_t* rec = base + p * h.record_size;
    grid.points[p] =
        Eigen::Vector3f(static_cast<float>(value(rec, g.x)), static_cast<float>(value(rec, g.y)),
                        static_cast<float>(value(rec, g.z)));
    if (g.label >= 0) grid.labels[p] = to_label(value(rec, g.label));
    if (g.normals()) normals[p] = to_normal(value(rec, g.nx), value(rec, g.ny), value(rec, g.nz));
  }
}

// DATA binary_compressed: the compressed and uncompressed sizes (uint32 each), then LZF data
// that decompress to the fields one after another (all points' values of field 0, then of
// field 1, ...). Throws on short or corrupt data or sizes that disagree with the header.
void read_compressed_points(const std::string& bytes, const Header& h, const GridFields& g,
                            PointGrid& grid, std::vector<Eigen::Vector3f>& normals,
                            const std::string& file) {
  const std::size_t n = grid.size();
  const auto* base = reinterpret_cast<const std::uint8_t*>(bytes.data()) + h.data_start;
  std::uint32_t compressed = 0, uncompressed = 0;  // checked by check_data_length
  std::memcpy(&compressed, base, 4);
  std::memcpy(&uncompressed, base + 4, 4);
  const auto data = detail::lzf_decompress(base + 8, compressed, uncompressed);
  if (!data) throw InputError(file, "DATA", "corrupt LZF data");
  std::vector<std::size_t> field_start(h.fields.size());
  std::size_t start = 0;
  for (std::size_t k = 0; k < h.fields.size(); ++k) {
    field_start[k] = start;
    start += n * static_cast<std::size_t>(h.fields[k].size) * h.fields[k].count;
  }
  auto value = [&](int k, std::size_t p) {
    const Field& f = h.fields[k];
    return read_binary_value(data->data() + field_start[k] + p * f.size * f.count, f);
  };
  for (std::size_t p = 0; p < n; ++p) {
    grid.points[p] =
        Eigen::Vector3f(static_cast<float>(value(g.x, p)), static_cast<float>(value(g.y, p)),
                        static_cast<float>(value(g.z, p)));
    if (g.label >= 0) grid.labels[p] = to_label(value(g.label, p));
    if (g.normals()) normals[p] = to_normal(value(g.nx, p), value(g.ny, p), value(g.nz, p));
  }
}

// Infinite coordinates become holes; a finite one beyond ±kMaxCoordinate is an error (no
// scene is that large: the body is random or corrupt).
void check_coordinates(PointGrid& grid, const std::string& file) {
  for (std::size_t p = 0; p < grid.points.size(); ++p) {
    Eigen::Vector3f& v = grid.points[p];
    if (!v.allFinite()) {
      v = PointGrid::hole();
      continue;
    }
    const float m = v.cwiseAbs().maxCoeff();
    if (m > kMaxCoordinate) {
      char value[32];
      std::snprintf(value, sizeof value, "%g", static_cast<double>(m));
      throw InputError(file, "DATA",
                       "point " + std::to_string(p) + " has a coordinate of magnitude " + value +
                           " (expected at most 1e6; a corrupt or random body?)");
    }
  }
}

}  // namespace

CloudFile parse_pcd_cloud(const std::string& bytes, const std::string& file) {
  const Header h = parse_header(bytes, file);
  const GridFields g = grid_fields(h, file);
  check_data_length(bytes, h, file);
  CloudFile out;
  PointGrid& grid = out.grid;
  grid = PointGrid(static_cast<int>(*h.width), static_cast<int>(*h.height));
  if (g.label >= 0) grid.labels.assign(grid.size(), kLabelNone);
  if (g.normals()) out.normals.assign(grid.size(), PointGrid::hole());
  if (h.data == "ascii") {
    read_ascii_points(bytes, h, g, grid, out.normals, file);
  } else if (h.data == "binary") {
    read_binary_points(bytes, h, g, grid, out.normals);
  } else {
    read_compressed_points(bytes, h, g, grid, out.normals, file);
  }
  check_coordinates(grid, file);
  out.viewpoint = h.viewpoint;
  out.floor_normal = h.floor_normal;
  return out;
}

PointGrid parse_pcd(const std::string& bytes, const std::string& file) {
  return parse_pcd_cloud(bytes, file).grid;
}

CloudFile read_pcd_cloud(const std::string& path) {
  return parse_pcd_cloud(read_regular_file(path, kMaxCloudBytes, "PCD"), path);
}

PointGrid read_pcd(const std::string& path) {
  return parse_pcd(read_regular_file(path, kMaxCloudBytes, "PCD"), path);
}

std::string format_pcd(const PointGrid& grid, PcdEncoding encoding) {
  if (!grid.consistent()) throw InputError("<point grid>", "", "inconsistent sizes");
  const bool labels = grid.has_labels();
  const std::size_t n = grid.size();
  std::ostringstream out;
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
      << (labels ? "FIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                 : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n")
      << "WIDTH " << grid.width << "\nHEIGHT " << grid.height
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA "
      << (encoding == PcdEncoding::kAscii    ? "ascii"
          : encoding == PcdEncoding::kBinary ? "binary"
                                             : "binary_compressed")
      << "\n";
  if (encoding == PcdEncoding::kAscii) {
    char buf[96];
    for (std::size_t p = 0; p < n; ++p) {
      const Eigen::Vector3f& v = grid.points[p];
      if (v.allFinite()) {
        std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", v.x(), v.y(), v.z());
      } else {
        std::snprintf(buf, sizeof buf, "nan nan nan");
      }
      out << buf;
      if (labels) out << ' ' << grid.labels[p];
      out << '\n';
    }
    return out.str();
  }
  const std::size_t record = labels ? 16 : 12;
  std::vector<std::uint8_t> data(n * record);
  for (std::size_t p = 0; p < n; ++p) {
    const float xyz[3] = {grid.points[p].x(), grid.points[p].y(), grid.points[p].z()};
    for (int k = 0; k < 3; ++k) {
      const std::size_t at =
          encoding == PcdEncoding::kBinary ? p * record + 4 * k : (k * n + p) * 4;
      std::memcpy(&data[at], &xyz[k], 4);
    }
    if (labels) {
      const std::size_t at = encoding == PcdEncoding::kBinary ? p * record + 12 : (3 * n + p) * 4;
      std::memcpy(&data[at], &grid.labels[p], 4);
    }
  }
  std::string header = out.str();
  if (encoding == PcdEncoding::kBinary) {
    header.append(reinterpret_cast<const char*>(data.data()), data.size());
    return header;
  }
  const std::vector<std::uint8_t> packed = detail::lzf_compress(data);
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(packed.size()),
                                  static_cast<std::uint32_t>(data.size())};
  header.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
  header.append(reinterpret_cast<const char*>(packed.data()), packed.size());
  return header;
}

void write_pcd(const std::string& path, const PointGrid& grid, PcdEncoding encoding) {
  const std::string bytes = format_pcd(grid, encoding);
  write_file_atomically(path, bytes);
}

}  // namespace osr::io
