#include "osr/io/template_folder.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"
#include "osr/vision/eigen_model.hpp"

namespace osr::io {

std::vector<cv::Mat> templates_from_folder(const std::string& dir) {
  std::vector<cv::Mat> out;
  for (const std::string& f : list_image_files(dir)) out.push_back(read_gray_image(f));
  return out;
}

namespace {

// templates.json's object boxes by file name; empty without the file or its boxes.
std::map<std::string, cv::Rect2f> index_boxes(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path index_path = fs::path(dir) / "templates.json";
  if (!fs::exists(index_path)) return {};
  const std::string where = index_path.string();
  nlohmann::json index;
  try {
    std::ifstream in(index_path);
    index = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw InputError(where, "", "not valid JSON");
  }
  if (!index.contains("templates")) return {};
  if (!index["templates"].is_array()) throw InputError(where, "templates", "expected a list");
  std::map<std::string, cv::Rect2f> by_file;
  for (const auto& e : index["templates"]) {
    if (!e.is_object() || !e.contains("file") || !e.contains("object_box")) continue;
    const auto& b = e["object_box"];
    if (!e["file"].is_string() || !b.is_array() || b.size() != 4 ||
        !std::all_of(b.begin(), b.end(), [](const auto& v) { return v.is_number(); }) ||
        !(b[2].get<double>() > 0 && b[3].get<double>() > 0))
      throw InputError(where, "object_box", "expected [x, y, w, h] with w, h > 0 and a file name");
    by_file[e["file"].get<std::string>()] =
        cv::Rect2f(b[0].get<float>(), b[1].get<float>(), b[2].get<float>(), b[3].get<float>());
  }
  return by_file;
}

}  // namespace

TemplateFolder read_template_folder(const std::string& dir) {
  const std::map<std::string, cv::Rect2f> boxes = index_boxes(dir);
  TemplateFolder folder;
  for (const std::string& f : list_image_files(dir)) {
    cv::Mat image = read_gray_image(f);
    const auto it = boxes.find(std::filesystem::path(f).filename().string());
    folder.object_boxes.push_back(it != boxes.end()
                                      ? it->second
                                      : vision::template_object_box(image, image.cols, image.rows));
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
