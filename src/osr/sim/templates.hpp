#pragma once
// Template images for the eigenspace detector as the chapter shot them (§3.1.1, Fig. 4–5):
// each of the 12 bottle kinds lying on the floor, seen by a camera 400 mm high at depression
// angles 10°, 20°, 30°, 40°, the bottle turned every 10°; 150×110 px, the bottle's appearance
// centred, background intensity 0 (or, as an option, the floor with the bottle's shadow).

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::sim {

struct TemplateOptions {
  int width = 150;                                         // px (a lying bottle: wider than high)
  int height = 110;                                        // px
  double camera_height_m = 0.40;                           // m, the chapter's camera height
  std::vector<double> depressions_deg = {10, 20, 30, 40};  // θp, degrees
  double rotation_step_deg = 10;                           // θr step, degrees (36 rotations)
  double focal_px = 540;        // px, the head camera's f_x; reduced where a bottle would
                                // not fit the template (one f per kind and depression)
  int margin_px = 3;            // px kept free around the bottle
  bool chapter_subset = false;  // the chapter's 432: 3 kinds per depression angle (kinds
                                // 0–2 at 10°, 3–5 at 20°, …) instead of all 12 × 4 × 36
  bool sunny = false;           // lit by the street scene's sun and sky instead of an overcast sky
  // Sunny only: one template set per sun azimuth (degrees from the optical axis, measured
  // toward the camera's left); empty: the street scene's own sun (seed 7).
  std::vector<double> sun_azimuths_deg;
  double sun_elevation_deg = 45;  // with sun_azimuths_deg
  // The rendered floor (asphalt, with the bottle's cast shadow) as background instead of
  // intensity 0 (the chapter's choice); object_box then comes from the render's labels.
  bool keep_ground = false;
  std::uint64_t seed = 7;  // sensor noise
  std::string validate() const;
};

struct TemplateImage {
  std::string file_name;  // kKK_dDD_rRRR.png
  int kind = 0;           // bottle kind 0…11
  double depression_deg = 0;
  double rotation_deg = 0;
  double focal_px = 0;         // focal length used
  double sun_azimuth_deg = 0;  // sunny with sun_azimuths_deg only
  cv::Mat image;               // CV_8UC3, background 0 (or the floor, keep_ground)
  cv::Rect object_box;         // the bottle's pixels' bounding box
};

// All templates in sun azimuth, kind, depression, rotation order. Throws osr::InvalidOptions on
// bad options.
std::vector<TemplateImage> render_templates(const TemplateOptions& options);

// templates.json: the options and one entry per image.
nlohmann::json templates_to_json(const TemplateOptions& options,
                                 const std::vector<TemplateImage>& images);

}  // namespace osr::sim
