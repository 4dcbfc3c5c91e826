#include "template_sources.hpp"

#include <fstream>
#include <sstream>

#include "osr/io/image_files.hpp"

namespace osr::tools {

std::vector<cv::Mat> templates_from_folder(const std::string& dir) {
  std::vector<cv::Mat> out;
  for (const std::string& f : io::list_image_files(dir)) out.push_back(io::read_gray_image(f));
  return out;
}

std::vector<cv::Mat> templates_from_voc(const std::vector<io::VocAnnotation>& photos,
                                        const vision::CutOptions& cut) {
  std::vector<cv::Mat> out;
  for (const auto& a : photos) {
    const cv::Mat gray = io::read_gray_image(a.image_path);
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

std::vector<io::VocAnnotation> voc_half(const std::vector<io::VocAnnotation>& all, int parity) {
  if (parity < 0) return all;
  std::vector<io::VocAnnotation> out;
  for (size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % 2) == parity) out.push_back(all[i]);
  return out;
}

double peak_memory_mib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream ss(line.substr(6));
      double kib = 0;
      ss >> kib;
      return kib / 1024.0;
    }
  }
  return 0.0;
}

}  // namespace osr::tools
