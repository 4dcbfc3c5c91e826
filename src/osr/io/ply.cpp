#include "osr/io/ply.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {

std::string format_ply(const PointGrid& grid, const std::vector<std::uint32_t>& labels) {
  if (!grid.consistent() || (!labels.empty() && labels.size() != grid.size())) {
    throw InputError("<point grid>", "", "labels and points disagree in size");
  }
  const std::size_t n = grid.count_valid();
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment osr scan, coloured by label\n"
      "element vertex " +
      std::to_string(n) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  out.reserve(out.size() + n * 15);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!grid.points[k].allFinite()) continue;
    char rec[15];
    std::memcpy(rec, grid.points[k].data(), 12);
    const auto c = label_rgb(labels.empty() ? 0 : labels[k]);
    std::memcpy(rec + 12, c.data(), 3);
    out.append(rec, sizeof rec);
  }
  return out;
}

void write_ply(const std::string& path, const PointGrid& grid,
               const std::vector<std::uint32_t>& labels) {
  const std::string bytes = format_ply(grid, labels);
  write_file_atomically(path, bytes);
}

}  // namespace osr::io

// ---- reading ----------------------------------------------------------------------------

namespace osr::io {
namespace {

constexpr long long kMaxPlyVertices = 200'000'000;
constexpr double kMaxPlyCoordinate = 1e6;  // as the PCD reader: beyond, a corrupt body

struct PlyProperty {
  std::string name;
  int size = 0;   // bytes
  char kind = 0;  // 'i' signed, 'u' unsigned, 'f' float
  std::size_t offset = 0;
};

// A PLY scalar type's size and kind; false when unknown.
bool ply_type(const std::string& t, int& size, char& kind) {
  static const struct {
    const char* name;
    int size;
    char kind;
  } types[] = {{"char", 1, 'i'},  {"int8", 1, 'i'},    {"uchar", 1, 'u'},  {"uint8", 1, 'u'},
               {"short", 2, 'i'}, {"int16", 2, 'i'},   {"ushort", 2, 'u'}, {"uint16", 2, 'u'},
               {"int", 4, 'i'},   {"int32", 4, 'i'},   {"uint", 4, 'u'},   {"uint32", 4, 'u'},
               {"float", 4, 'f'}, {"float32", 4, 'f'}, {"double", 8, 'f'}, {"float64", 8, 'f'}};
  for (const auto& e : types) {
    if (t == e.name) {
      size = e.size, kind = e.kind;
      return true;
    }
  }
  return false;
}

struct PlyHeader {
  bool ascii = false;
  long long vertices = -1;
  std::vector<PlyProperty> props;  // the vertex element's
  std::size_t record = 0;          // bytes of a binary vertex
  std::size_t data_start = 0;
  std::optional<Eigen::Vector3d> viewpoint, floor_normal;
};

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

// A "comment viewpoint|floor_normal X Y Z" line into the header.
void read_comment(const std::vector<std::string>& w, PlyHeader& h, const std::string& file) {
  if (w.size() < 2 || (w[1] != "viewpoint" && w[1] != "floor_normal")) return;
  const auto v = detail::parse_vector3(w, 2);
  if (!v || (w[1] == "floor_normal" && !(v->norm() > 0)))
    throw InputError(file, "comment " + w[1],
                     "expected three finite numbers" +
                         std::string(w[1] == "floor_normal" ? ", not all zero" : ""));
  (w[1] == "viewpoint" ? h.viewpoint : h.floor_normal) = v;
}

PlyHeader parse_ply_header(const std::string& bytes, const std::string& file) {
  PlyHeader h;
  if (bytes.compare(0, 4, "ply\n") != 0 && bytes.compare(0, 5, "ply\r\n") != 0)
    throw InputError(file, "", "not a PLY file (no 'ply' first line)");
  std::size_t pos = bytes.find('\n') + 1;
  bool have_format = false, in_vertex = false, seen_vertex = false, done = false;
  while (pos < bytes.size() && !done) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) break;
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = words_of(line);
    if (w.empty()) continue;
    if (w[0] == "format") {
      if (w.size() != 3 || (w[1] != "ascii" && w[1] != "binary_little_endian"))
        throw InputError(file, "format",
                         "expected 'ascii' or 'binary_little_endian' 1.0, got '" + line + "'");
      h.ascii = w[1] == "ascii";
      have_format = true;
    } else if (w[0] == "comment") {
      read_comment(w, h, file);
    } else if (w[0] == "obj_info") {
      continue;
    } else if (w[0] == "element") {
      if (w.size() != 3) throw InputError(file, "element", "malformed line '" + line + "'");
      if (seen_vertex && in_vertex) in_vertex = false;
      if (w[1] == "vertex") {
        if (seen_vertex) throw InputError(file, "element", "two vertex elements");
        char* end = nullptr;
        h.vertices = std::strtoll(w[2].c_str(), &end, 10);
        if (*end != '\0' || h.vertices < 0 || h.vertices > kMaxPlyVertices)
          throw InputError(file, "element vertex",
                           "expected a count in [0, 2e8], got '" + w[2] + "'");
        seen_vertex = in_vertex = true;
      } else if (!seen_vertex && !h.ascii) {
        throw InputError(file, "element",
                         "'" + w[1] + "' before the vertices (only vertices first are read)");
      } else if (!seen_vertex) {
        throw InputError(file, "element", "'" + w[1] + "' before the vertices");
      }
    } else if (w[0] == "property") {
      if (!in_vertex) continue;  // another element's (faces after the vertices)
      if (w.size() >= 2 && w[1] == "list")
        throw InputError(file, "property", "a list property in the vertex element");
      PlyProperty p;
      if (w.size() != 3 || !ply_type(w[1], p.size, p.kind))
        throw InputError(file, "property", "unknown or malformed '" + line + "'");
      p.name = w[2];
      p.offset = h.record;
      h.record += static_cast<std::size_t>(p.size);
      h.props.push_back(p);
    } else if (w[0] == "end_header") {
      done = true;
    } else {
      throw InputError(file, w[0], "unknown PLY header line '" + line + "'");
    }
  }
  if (!done) throw InputError(file, "end_header", "missing: truncated header");
  if (!have_format) throw InputError(file, "format", "missing");
  if (!seen_vertex) throw InputError(file, "element vertex", "missing: no points");
  h.data_start = pos;
  return h;
}

int property_index(const PlyHeader& h, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    for (std::size_t k = 0; k < h.props.size(); ++k)
      if (h.props[k].name == n) return static_cast<int>(k);
  }
  return -1;
}

double binary_value(const std::uint8_t* p, const PlyProperty& f) {
  switch (f.kind * 16 + f.size) {
    case 'f' * 16 + 4: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case 'f' * 16 + 8: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
    case 'i' * 16 + 1: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return v;
    }
    case 'u' * 16 + 1:
      return p[0];
    case 'i' * 16 + 2: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case 'u' * 16 + 2: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    case 'i' * 16 + 4: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

CloudFile parse_ply(const std::string& bytes, const std::string& file) {
  const PlyHeader h = parse_ply_header(bytes, file);
  const int x = property_index(h, {"x"}), y = property_index(h, {"y"}),
            z = property_index(h, {"z"});
  if (x < 0 || y < 0 || z < 0) throw InputError(file, "property", "the vertices need x, y and z");
  const int nx = property_index(h, {"nx", "normal_x"}), ny = property_index(h, {"ny", "normal_y"}),
            nz = property_index(h, {"nz", "normal_z"});
  const bool normals = nx >= 0 && ny >= 0 && nz >= 0;
  const int label = property_index(h, {"label"});
  const auto n = static_cast<std::size_t>(h.vertices);
  if (!h.ascii && (bytes.size() - h.data_start) / std::max<std::size_t>(1, h.record) < n)
    throw InputError(file, "DATA",
                     "truncated binary data: " + std::to_string(bytes.size() - h.data_start) +
                         " bytes for " + std::to_string(n) + " vertices of " +
                         std::to_string(h.record) + " bytes");
  if (h.ascii && (bytes.size() - h.data_start) / 2 / h.props.size() + 1 < n)
    throw InputError(file, "DATA",
                     "truncated: too few bytes for " + std::to_string(n) + " vertices");
  CloudFile out;
  out.grid = PointGrid(static_cast<int>(n), n > 0 ? 1 : 0);
  if (label >= 0) out.grid.labels.assign(n, kLabelNone);
  if (normals) out.normals.assign(n, PointGrid::hole());
  std::vector<double> v(h.props.size());
  std::size_t pos = h.data_start;
  for (std::size_t p = 0; p < n; ++p) {
    if (h.ascii) {
      std::size_t eol = bytes.find('\n', pos);
      if (pos >= bytes.size())
        throw InputError(
            file, "DATA",
            "truncated: " + std::to_string(p) + " of " + std::to_string(n) + " vertices present");
      if (eol == std::string::npos) eol = bytes.size();
      const std::vector<std::string> w = words_of(bytes.substr(pos, eol - pos));
      pos = eol + 1;
      if (w.size() != h.props.size())
        throw InputError(file, "DATA",
                         "vertex " + std::to_string(p) + " has " + std::to_string(w.size()) +
                             " values, expected " + std::to_string(h.props.size()));
      for (std::size_t k = 0; k < w.size(); ++k) {
        char* end = nullptr;
        v[k] = std::strtod(w[k].c_str(), &end);
        if (end == w[k].c_str() || *end != '\0')
          throw InputError(file, "DATA",
                           "vertex " + std::to_string(p) + ": '" + w[k] + "' is not a number");
      }
    } else {
      const auto* rec =
          reinterpret_cast<const std::uint8_t*>(bytes.data()) + h.data_start + p * h.record;
      for (std::size_t k = 0; k < h.props.size(); ++k)
        v[k] = binary_value(rec + h.props[k].offset, h.props[k]);
    }
    Eigen::Vector3f q(static_cast<float>(v[x]), static_cast<float>(v[y]), static_cast<float>(v[z]));
    if (!q.allFinite()) {
      q = PointGrid::hole();
    } else if (q.cwiseAbs().maxCoeff() > kMaxPlyCoordinate) {
      throw InputError(
          file, "DATA",
          "vertex " + std::to_string(p) + " has a coordinate beyond 1e6 (a corrupt body?)");
    }
    out.grid.points[p] = q;
    if (normals)
      out.normals[p] = Eigen::Vector3f(static_cast<float>(v[nx]), static_cast<float>(v[ny]),
                                       static_cast<float>(v[nz]));
    if (label >= 0)
      out.grid.labels[p] = std::isfinite(v[label]) && v[label] >= 0 && v[label] < 4294967296.0
                               ? static_cast<std::uint32_t>(v[label])
                               : 0u;
  }
  out.viewpoint = h.viewpoint;
  out.floor_normal = h.floor_normal;
  return out;
}

CloudFile read_ply(const std::string& path) {
  return parse_ply(read_regular_file(path, kMaxCloudBytes, "PLY"), path);
}

}  // namespace osr::io
