#pragma once
// Where `osr train`, `osr eval detect` and `osr bench detect` get their templates: a folder of
// images, templates cut from Pascal-VOC annotated photos, or the built-in synthetic set.

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "osr/io/voc_annotation.hpp"
#include "osr/vision/template_cutting.hpp"

namespace osr::io {

// Every image of the folder, grayscale. Throws InputError (missing/empty folder, a file
// that is not an image).
std::vector<cv::Mat> templates_from_folder(const std::string& dir);

// A folder of templates with where the object lies in each (the image's own pixels): from the
// folder's templates.json (`osr sim templates`) where it names the image, else the image's
// bright pixels (vision::template_object_box, the black-background templates). Throws
// InputError as templates_from_folder does, and on a templates.json that is not JSON or
// has a malformed object_box.
struct TemplateFolder {
  std::vector<cv::Mat> images;
  std::vector<cv::Rect2f> object_boxes;  // one per image
};
TemplateFolder read_template_folder(const std::string& dir);

// templates.json's object boxes by image file name, each with its key for messages
// ("templates[3].object_box"). Throws InputError (`where` names the file) on text that is not
// JSON, an entry without a file name, or a box that is not [x, y, w, h] with w, h > 0.
// read_template_folder also refuses a box outside its image.
struct TemplateIndexBox {
  cv::Rect2f box;
  std::string key;
};
std::map<std::string, TemplateIndexBox> parse_templates_index(const std::string& text,
                                                              const std::string& where);

// Templates cut, aligned and augmented from the boxes of the given annotated photos.
std::vector<cv::Mat> templates_from_voc(const std::vector<VocAnnotation>& photos,
                                        const vision::CutOptions& cut = {});

// Which half of a VOC folder: all photos, the even-numbered (by sorted name) or the odd ones.
std::vector<VocAnnotation> voc_half(const std::vector<VocAnnotation>& all, int parity);

}  // namespace osr::io
