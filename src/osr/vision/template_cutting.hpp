#pragma once
// Templates cut from annotated photos (Pascal-VOC boxes, `osr train --from-voc`): each box is
// cut, aligned so that the bottle's long axis runs along the template's width (boxes taller
// than wide are turned by 90°), resized to the template size, and augmented as the chapter's
// set turns the bottle: the half-turn, the mirror image and small in-plane rotations.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::vision {

struct CutOptions {
  int width = 150;   // template width, pixels (the bottle's long axis)
  int height = 110;  // template height, pixels
  std::vector<double> rotations_deg = {-10.0, 10.0};  // extra in-plane turns about the box centre
  bool half_turn = true;                              // add the box turned by 180°
  bool mirror = true;                                 // add the mirror image (and its half-turn)
  int min_box_side = 12;  // pixels: smaller boxes are skipped (too little detail)
  std::string validate() const;
};

// Templates (CV_8UC1, width×height) cut from a CV_8UC1 photo at each box (pixels, clipped to
// the image). Per box: 1 aligned cut, ×2 with the half-turn, ×2 with the mirror, plus the
// rotations (each with the same half-turn/mirror copies).
std::vector<cv::Mat> cut_templates(const cv::Mat& gray, const std::vector<cv::Rect>& boxes,
                                   const CutOptions& options = {});

}  // namespace osr::vision
