#include "osr/eval/simulator_templates.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "osr/core/error.hpp"
#include "osr/sim/templates.hpp"

namespace osr::eval {

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

std::string describe(const SimulatorTemplates& set) {
  std::string d = "osr sim templates --chapter-432";
  if (set.keep_ground) d += " --ground";
  if (set.sunny_too) {
    d += ", and the same with --sunny";
    if (!set.sun_azimuths_deg.empty()) {
      d += " --sun-azimuths ";
      for (std::size_t i = 0; i < set.sun_azimuths_deg.size(); ++i) {
        if (i) d += ',';
        d += short_number(set.sun_azimuths_deg[i]);
      }
    }
  }
  return d;
}

vision::EigenModel simulator_template_model(int width, int height, int k,
                                            const SimulatorTemplates& set) {
  sim::TemplateOptions so;
  so.chapter_subset = true;
  so.keep_ground = set.keep_ground;
  std::vector<cv::Mat> gray_templates;
  std::vector<cv::Rect2f> boxes;
  for (const bool sunny : {false, true}) {
    if (sunny && !set.sunny_too) continue;
    so.sunny = sunny;
    so.sun_azimuths_deg = sunny ? set.sun_azimuths_deg : std::vector<double>{};
    for (const auto& ti : sim::render_templates(so)) {
      cv::Mat gray;
      cv::cvtColor(ti.image, gray, cv::COLOR_BGR2GRAY);
      gray_templates.push_back(gray);
      boxes.emplace_back(ti.object_box);
    }
  }
  vision::TrainingOptions t;
  t.width = width;
  t.height = height;
  t.k = k;
  auto trained = vision::train_eigen_model(gray_templates, t, boxes);
  if (!trained.model) throw InvalidOptions("simulator_template_model: " + trained.error);
  return std::move(*trained.model);
}

}  // namespace osr::eval
