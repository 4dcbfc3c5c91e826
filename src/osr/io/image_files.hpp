#pragma once
// Reading images and folders of images for `osr train`, `osr detect` and `osr eval detect`.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace osr::io {

// True for the extensions read as images: .png .jpg .jpeg .bmp .pgm .ppm .pnm .tif .tiff
// (any case).
bool has_image_extension(const std::string& path);

// The image files of a folder (not recursive), sorted by name. Throws InputError when the folder
// is missing or holds no image files.
std::vector<std::string> list_image_files(const std::string& dir);

// A grayscale (luminance, CV_8UC1) image. Throws InputError when the file is missing or is not
// an image OpenCV can decode.
cv::Mat read_gray_image(const std::string& path);

// A colour image (BGR, CV_8UC3), read with the same checks as read_gray_image.
cv::Mat read_colour_image(const std::string& path);

// Writes a PNG (or whatever the extension says) through a temporary and a rename, so the old
// file stays whole when writing fails. Throws InputError on failure.
void write_image(const cv::Mat& image, const std::string& path);

}  // namespace osr::io
