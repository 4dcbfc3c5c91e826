#include "osr/io/detail/yaml_reader.hpp"

#include <cmath>
#include <optional>

#include "osr/io/config_error.hpp"

namespace osr::io::detail {

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlNode YamlNode::parse(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "",
                     "not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  if (!root.IsMap()) throw InputError(file, "", "expected a YAML mapping at the top level");
  return YamlNode(root, file, "");
}

std::string YamlNode::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlNode::fail(const std::string& key, const std::string& what) const {
  throw InputError(file_, key_path(key), what);
}

namespace {
// The first entry of a mapping whose key is `key`, as yaml-cpp's operator[] finds it, but
// comparing each key's text in place: operator[] copies every key it passes into a string and
// makes a node for a missing one (half the reader's own allocations, costly under ASan).
std::optional<YAML::Node> lookup(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return std::nullopt;
  for (const auto& entry : map)
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return entry.second;
  return std::nullopt;
}

// yaml-cpp's own conversion (as<double>() without the exception it throws on a bad value).
bool parse_double(const YAML::Node& n, double* out) {
  return n.IsScalar() && YAML::convert<double>::decode(n, *out) && std::isfinite(*out);
}
}  // namespace

bool YamlNode::has(const std::string& key) const { return lookup(node_, key).has_value(); }

YamlNode YamlNode::child(const std::string& key) const {
  const auto c = lookup(node_, key);
  if (!c) fail(key, "missing");
  if (!c->IsMap()) fail(key, "expected a mapping");
  return YamlNode(*c, file_, key_path(key));
}

double YamlNode::number(const std::string& key) const {
  const auto n = lookup(node_, key);
  if (!n) fail(key, "missing (expected a number)");
  double v = 0;
  if (!parse_double(*n, &v)) fail(key, "expected a finite number");
  return v;
}

double YamlNode::number_or(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlNode::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, "expected a number > 0, got " + lookup(node_, key)->Scalar());
  return v;
}

long long YamlNode::integer(const std::string& key) const {
  const auto n = lookup(node_, key);
  if (!n) fail(key, "missing (expected an integer)");
  long long v = 0;
  if (!YAML::convert<long long>::decode(*n, v)) fail(key, "expected an integer");
  return v;
}

long long YamlNode::integer_in(const std::string& key, long long min, long long max) const {
  const long long v = integer(key);
  if (v < min || v > max)
    fail(key, "expected an integer in " + std::to_string(min) + " … " + std::to_string(max) +
                  ", got " + std::to_string(v));
  return v;
}

std::string YamlNode::text(const std::string& key) const {
  const auto n = lookup(node_, key);
  if (!n) fail(key, "missing (expected a string)");
  if (!n->IsScalar()) fail(key, "expected a string");
  return n->Scalar();
}

std::vector<double> YamlNode::numbers_any(const std::string& key) const {
  const auto list = lookup(node_, key);
  if (!list) fail(key, "missing (expected a list of numbers)");
  if (!list->IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  out.reserve(list->size());
  for (const auto& item : *list) {
    double v = 0;
    if (!parse_double(item, &v)) fail(key, "expected a list of finite numbers");
    out.push_back(v);
  }
  return out;
}

std::vector<double> YamlNode::numbers(const std::string& key, std::size_t count) const {
  std::vector<double> out = numbers_any(key);
  if (out.size() != count)
    fail(key, "expected " + std::to_string(count) + " numbers, got " + std::to_string(out.size()));
  return out;
}

Eigen::Vector3d YamlNode::vector3(const std::string& key) const {
  const auto v = numbers(key, 3);
  return {v[0], v[1], v[2]};
}

std::vector<double> YamlNode::matrix(const std::string& key, int rows, int cols) const {
  const YamlNode m = child(key);
  if (m.integer("rows") != rows) m.fail("rows", "expected " + std::to_string(rows));
  if (m.integer("cols") != cols) m.fail("cols", "expected " + std::to_string(cols));
  return m.numbers("data", static_cast<std::size_t>(rows * cols));
}

void YamlNode::only_keys(std::initializer_list<const char*> known) const {
  for (const auto& entry : node_) {
    const std::string& key = entry.first.Scalar();
    bool ok = false;
    for (const char* k : known) ok = ok || key == k;
    if (ok) continue;
    std::string list;
    for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    fail(key, "unknown key (expected one of: " + list + ")");
  }
}

}  // namespace osr::io::detail
