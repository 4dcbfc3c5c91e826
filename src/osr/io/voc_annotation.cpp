#include "osr/io/voc_annotation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "osr/io/config_error.hpp"

namespace osr::io {

namespace fs = std::filesystem;

namespace {

struct Element {
  size_t begin = std::string::npos;  // first byte of the content
  size_t end = std::string::npos;    // one past its last byte
  bool found() const { return begin != std::string::npos; }
};

// The first <tag>…</tag> in text[from, to) (no attributes on the tags we read).
Element find_element(const std::string& text, const std::string& tag, size_t from, size_t to) {
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  Element e;
  const size_t a = text.find(open, from);
  if (a == std::string::npos || a >= to) return e;
  const size_t b = text.find(close, a + open.size());
  if (b == std::string::npos || b + close.size() > to) return e;
  e.begin = a + open.size();
  e.end = b;
  return e;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

std::string text_of(const std::string& text, const std::string& tag, size_t from, size_t to,
                    const std::string& file, const std::string& key) {
  const Element e = find_element(text, tag, from, to);
  if (!e.found()) throw InputError(file, key, "missing <" + tag + ">");
  return trim(text.substr(e.begin, e.end - e.begin));
}

// A coordinate: an integer or decimal number (some exporters write 12.0).
double number_of(const std::string& text, const std::string& tag, size_t from, size_t to,
                 const std::string& file, const std::string& key) {
  const std::string s = text_of(text, tag, from, to, file, key);
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size() || !std::isfinite(v))
    throw InputError(file, key, "expected a number, got '" + s + "'");
  return v;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "cannot open");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

VocAnnotation parse_voc_annotation(const std::string& xml, const std::string& file) {
  const Element root = find_element(xml, "annotation", 0, xml.size());
  if (!root.found()) throw InputError(file, "", "not a Pascal-VOC annotation (no <annotation>)");
  VocAnnotation a;
  a.xml_path = file;
  const std::string filename = text_of(xml, "filename", root.begin, root.end, file, "filename");
  if (filename.empty() || filename.find('/') != std::string::npos || filename == "..")
    throw InputError(file, "filename", "expected a plain file name beside the annotation");
  a.image_path = (fs::path(file).parent_path() / filename).string();
  const Element size = find_element(xml, "size", root.begin, root.end);
  if (!size.found()) throw InputError(file, "size", "missing <size>");
  a.width = static_cast<int>(number_of(xml, "width", size.begin, size.end, file, "size.width"));
  a.height = static_cast<int>(number_of(xml, "height", size.begin, size.end, file, "size.height"));
  if (a.width < 1 || a.height < 1 || a.width > 100000 || a.height > 100000)
    throw InputError(file, "size", "image size must be positive");
  size_t from = root.begin;
  for (int index = 0;; ++index) {
    const Element obj = find_element(xml, "object", from, root.end);
    if (!obj.found()) break;
    const std::string key = "object[" + std::to_string(index) + "]";
    VocObject o;
    o.name = text_of(xml, "name", obj.begin, obj.end, file, key + ".name");
    const Element bb = find_element(xml, "bndbox", obj.begin, obj.end);
    if (!bb.found()) throw InputError(file, key + ".bndbox", "missing <bndbox>");
    const double xmin = number_of(xml, "xmin", bb.begin, bb.end, file, key + ".xmin");
    const double xmax = number_of(xml, "xmax", bb.begin, bb.end, file, key + ".xmax");
    const double ymin = number_of(xml, "ymin", bb.begin, bb.end, file, key + ".ymin");
    const double ymax = number_of(xml, "ymax", bb.begin, bb.end, file, key + ".ymax");
    if (!(xmax > xmin && ymax > ymin))
      throw InputError(file, key + ".bndbox", "expected xmin < xmax and ymin < ymax");
    if (xmin < -1 || ymin < -1 || xmax > a.width + 1 || ymax > a.height + 1)
      throw InputError(file, key + ".bndbox", "box lies outside the image size");
    const int x0 = std::max(0, static_cast<int>(std::lround(xmin)));
    const int y0 = std::max(0, static_cast<int>(std::lround(ymin)));
    const int x1 = std::min(a.width, static_cast<int>(std::lround(xmax)));
    const int y1 = std::min(a.height, static_cast<int>(std::lround(ymax)));
    o.box = cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
    a.objects.push_back(o);
    from = obj.end;
  }
  return a;
}

VocAnnotation read_voc_annotation(const std::string& path) {
  return parse_voc_annotation(read_text(path), path);
}

std::vector<VocAnnotation> read_voc_folder(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "", "no such folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file(ec) && entry.path().extension() == ".xml")
      files.push_back(entry.path().string());
  if (files.empty()) throw InputError(dir, "", "no Pascal-VOC .xml annotations in the folder");
  std::sort(files.begin(), files.end());
  std::vector<VocAnnotation> out;
  for (const auto& f : files) out.push_back(read_voc_annotation(f));
  return out;
}

}  // namespace osr::io
