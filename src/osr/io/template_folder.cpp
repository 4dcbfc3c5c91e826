#include "osr/io/template_folder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/io/read_file.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr::io {

std::vector<cv::Mat> templates_from_folder(const std::string& dir) {
  std::vector<cv::Mat> out;
  for (const std::string& f : list_image_files(dir)) out.push_back(read_gray_image(f));
  return out;
}

namespace {

// Half a pixel of slack: boxes are written from float pixel edges.
constexpr double kBoxSlack = 0.5;
// No template side is larger (vision::TrainingOptions: 4096); a box must fit an image.
constexpr double kMaxBoxEdge = 1e5;

std::string templates_json_path(const std::string& dir) {
  return (std::filesystem::path(dir) / "templates.json").string();
}

}  // namespace

std::map<std::string, TemplateIndexBox> parse_templates_index(const std::string& text,
                                                              const std::string& where) {
  const nlohmann::json index = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (index.is_discarded()) throw InputError(where, "", "not valid JSON");
  if (!index.is_object()) throw InputError(where, "", "expected a JSON object");
  if (!index.contains("templates")) return {};
  const nlohmann::json& list = index["templates"];
  if (!list.is_array()) throw InputError(where, "templates", "expected a list");
  std::map<std::string, TemplateIndexBox> by_file;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& e = list[i];
    const std::string key = "templates[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("file") || !e["file"].is_string())
      throw InputError(where, key, "expected an object with a \"file\" name");
    if (!e.contains("object_box")) continue;  // found by brightness, as without the index
    const nlohmann::json& b = e["object_box"];
    const bool numbers =
        b.is_array() && b.size() == 4 && std::all_of(b.begin(), b.end(), [](const auto& v) {
          return v.is_number() && std::abs(v.template get<double>()) <= kMaxBoxEdge;
        });
    // Checked as the floats they are kept as (1e-320 > 0, but not as a float).
    const cv::Rect2f box = numbers ? cv::Rect2f(b[0].get<float>(), b[1].get<float>(),
                                                b[2].get<float>(), b[3].get<float>())
                                   : cv::Rect2f();
    if (!numbers || !(box.width > 0 && box.height > 0))
      throw InputError(where, key + ".object_box",
                       "expected [x, y, w, h] with w, h > 0 (pixels of the template)");
    by_file[e["file"].get<std::string>()] = TemplateIndexBox{box, key + ".object_box"};
  }
  return by_file;
}

TemplateFolder read_template_folder(const std::string& dir) {
  const std::string where = templates_json_path(dir);
  std::error_code ec;
  const std::map<std::string, TemplateIndexBox> boxes =
      std::filesystem::symlink_status(where, ec).type() == std::filesystem::file_type::not_found
          ? std::map<std::string, TemplateIndexBox>{}
          : parse_templates_index(read_regular_file(where, kMaxAnnotationBytes, "templates.json"),
                                  where);
  TemplateFolder folder;
  for (const std::string& f : list_image_files(dir)) {
    cv::Mat image = read_gray_image(f);
    const auto it = boxes.find(std::filesystem::path(f).filename().string());
    if (it == boxes.end()) {
      folder.object_boxes.push_back(vision::template_object_box(image, image.cols, image.rows));
    } else {
      const cv::Rect2f& b = it->second.box;
      if (!(b.x >= -kBoxSlack && b.y >= -kBoxSlack && b.x + b.width <= image.cols + kBoxSlack &&
            b.y + b.height <= image.rows + kBoxSlack))
        throw InputError(where, it->second.key,
                         "box lies outside " + it->first + " (" + std::to_string(image.cols) + "×" +
                             std::to_string(image.rows) + " pixels)");
      folder.object_boxes.push_back(b);
    }
    folder.images.push_back(std::move(image));
  }
  return folder;
}

std::vector<cv::Mat> templates_from_voc(const std::vector<VocAnnotation>& photos,
                                        const vision::CutOptions& cut) {
  std::vector<cv::Mat> out;
  for (const auto& a : photos) {
    const cv::Mat gray = read_gray_image(a.image_path);
    std::vector<cv::Rect> boxes;
    // Boxes are given in the annotation's <size>; scale them if the photo differs.
    const double sx = static_cast<double>(gray.cols) / a.width;
    const double sy = static_cast<double>(gray.rows) / a.height;
    for (const auto& o : a.objects)
      boxes.emplace_back(cv::Rect(cvRound(o.box.x * sx), cvRound(o.box.y * sy),
                                  cvRound(o.box.width * sx), cvRound(o.box.height * sy)));
    const auto cuts = vision::cut_templates(gray, boxes, cut);
    out.insert(out.end(), cuts.begin(), cuts.end());
  }
  return out;
}

std::vector<VocAnnotation> voc_half(const std::vector<VocAnnotation>& all, int parity) {
  if (parity < 0) return all;
  std::vector<VocAnnotation> out;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % 2) == parity) out.push_back(all[i]);
  return out;
}

}  // namespace osr::io
