#include "osr/io/voc_annotation.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include "osr/io/config_error.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {

namespace fs = std::filesystem;

namespace {

using tinyxml2::XMLElement;

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// " (line N)": where in the file an element starts, for the error messages.
std::string at_line(const XMLElement& e) {
  return " (line " + std::to_string(e.GetLineNum()) + ")";
}

// The first child <tag> of `parent`; throws naming `key` when there is none.
const XMLElement& child(const XMLElement& parent, const char* tag, const std::string& file,
                        const std::string& key) {
  const XMLElement* e = parent.FirstChildElement(tag);
  if (!e) throw InputError(file, key, std::string("missing <") + tag + ">" + at_line(parent));
  return *e;
}

// The element's own text, trimmed: its text and CDATA children joined (comments between them
// dropped, entities resolved).
std::string text_of(const XMLElement& e) {
  std::string text;
  for (const tinyxml2::XMLNode* n = e.FirstChild(); n; n = n->NextSibling())
    if (const tinyxml2::XMLText* t = n->ToText()) text += t->Value();
  return trim(text);
}

// A coordinate: an integer or decimal number (some exporters write 12.0).
double number_of(const XMLElement& parent, const char* tag, const std::string& file,
                 const std::string& key) {
  const XMLElement& e = child(parent, tag, file, key);
  const std::string s = text_of(e);
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size() || !std::isfinite(v))
    throw InputError(file, key, "expected a number, got '" + s + "'" + at_line(e));
  return v;
}

// Line `n` (1-based) of `text`, trimmed and cut to 120 characters (a VOC line is shorter), for
// an error message.
std::string line_of(const std::string& text, int n) {
  size_t begin = 0;
  for (int k = 1; k < n && begin != std::string::npos; ++k) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos || begin >= text.size()) return {};
  const std::string line = trim(text.substr(begin, text.find('\n', begin) - begin));
  constexpr size_t kShown = 120;
  return line.size() > kShown ? line.substr(0, kShown) + "…" : line;
}

std::string read_text(const std::string& path) {
  return read_regular_file(path, kMaxAnnotationBytes, "Pascal-VOC annotation");
}

// An image side in pixels: positive and far below what would overflow an int.
constexpr double kMaxImageSide = 100000;

}  // namespace

VocAnnotation parse_voc_annotation(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    const int line = doc.ErrorLineNum();
    throw InputError(file, "",
                     "not a Pascal-VOC annotation: malformed XML at line " + std::to_string(line) +
                         " (" + doc.ErrorName() + "): '" + line_of(xml, line) + "'");
  }
  const XMLElement* root = doc.RootElement();
  if (!root || std::string_view(root->Name()) != "annotation")
    throw InputError(file, "", "not a Pascal-VOC annotation (no <annotation>)");
  VocAnnotation a;
  a.xml_path = file;
  const std::string filename = text_of(child(*root, "filename", file, "filename"));
  if (filename.empty() || filename.find('/') != std::string::npos || filename == "..")
    throw InputError(file, "filename", "expected a plain file name beside the annotation");
  a.image_path = (fs::path(file).parent_path() / filename).string();
  const XMLElement& size = child(*root, "size", file, "size");
  const double width = number_of(size, "width", file, "size.width");
  const double height = number_of(size, "height", file, "size.height");
  if (!(width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide))
    throw InputError(file, "size", "expected width and height in 1 … 100000" + at_line(size));
  a.width = static_cast<int>(width);
  a.height = static_cast<int>(height);
  int index = 0;
  for (const XMLElement* obj = root->FirstChildElement("object"); obj;
       obj = obj->NextSiblingElement("object"), ++index) {
    const std::string key = "object[" + std::to_string(index) + "]";
    VocObject o;
    o.name = text_of(child(*obj, "name", file, key + ".name"));
    const XMLElement& bb = child(*obj, "bndbox", file, key + ".bndbox");
    const double xmin = number_of(bb, "xmin", file, key + ".xmin");
    const double xmax = number_of(bb, "xmax", file, key + ".xmax");
    const double ymin = number_of(bb, "ymin", file, key + ".ymin");
    const double ymax = number_of(bb, "ymax", file, key + ".ymax");
    if (!(xmax > xmin && ymax > ymin))
      throw InputError(file, key + ".bndbox", "expected xmin < xmax and ymin < ymax" + at_line(bb));
    if (xmin < -1 || ymin < -1 || xmax > a.width + 1 || ymax > a.height + 1)
      throw InputError(file, key + ".bndbox", "box lies outside the image size" + at_line(bb));
    // Clamped into the image: a box given up to a pixel beyond an edge keeps one pixel inside.
    const int x0 = std::clamp(static_cast<int>(std::lround(xmin)), 0, a.width - 1);
    const int y0 = std::clamp(static_cast<int>(std::lround(ymin)), 0, a.height - 1);
    const int x1 = std::min(a.width, static_cast<int>(std::lround(xmax)));
    const int y1 = std::min(a.height, static_cast<int>(std::lround(ymax)));
    o.box = cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
    a.objects.push_back(o);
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
