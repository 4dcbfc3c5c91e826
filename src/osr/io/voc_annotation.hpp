#pragma once
// Pascal-VOC annotations (one .xml per photo, as in ../shared/data/bottles/images): the image
// size and the objects' boxes. A strict reader for that one layout, on a real XML parser
// (tinyxml2): comments, attributes, CDATA and entities read as XML says.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::io {

struct VocObject {
  std::string name;  // class, e.g. "Plastic-bottle"
  cv::Rect box;      // pixels: x = xmin, y = ymin, width = xmax − xmin, height = ymax − ymin
};

struct VocAnnotation {
  std::string xml_path;       // the annotation file
  std::string image_path;     // the photo it describes (its <filename>, beside the xml)
  int width = 0, height = 0;  // <size>, pixels
  std::vector<VocObject> objects;
};

// Parses one annotation; `file` names it in errors and locates the image. Throws InputError
// naming the file and the element that is missing or malformed.
VocAnnotation parse_voc_annotation(const std::string& xml_text, const std::string& file);
VocAnnotation read_voc_annotation(const std::string& path);

// Every *.xml of a folder, sorted by name. Throws InputError when the folder is missing or has
// none.
std::vector<VocAnnotation> read_voc_folder(const std::string& dir);

}  // namespace osr::io
