#include "osr/io/image_files.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "osr/io/atomic_file.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/detail/image_check.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {

namespace fs = std::filesystem;

bool has_image_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".pnm", ".tif", ".tiff"})
    if (ext == e) return true;
  return false;
}

std::vector<std::string> list_image_files(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "", "no such folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file(ec) && has_image_extension(entry.path().string()))
      files.push_back(entry.path().string());
  if (ec) throw InputError(dir, "", "cannot list the folder: " + ec.message());
  if (files.empty()) throw InputError(dir, "", "no image files (PNG/JPEG/…) in the folder");
  std::sort(files.begin(), files.end());
  return files;
}

namespace {

// The file checked as a regular file of bounded size, JPEG and PNG through their own decoders
// (so their warnings are our error), then decoded by OpenCV with `flags`.
cv::Mat read_image(const std::string& path, int flags) {
  const std::string bytes = read_regular_file(path, kMaxImageBytes, "image");
  if (detail::looks_like_jpeg(bytes)) detail::check_jpeg(bytes, path);
  if (detail::looks_like_png(bytes)) detail::check_png(bytes, path);
  cv::Mat image;
  try {
    image = cv::imread(path, flags);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) throw InputError(path, "", "not an image OpenCV can read");
  return image;
}

}  // namespace

cv::Mat read_gray_image(const std::string& path) { return read_image(path, cv::IMREAD_GRAYSCALE); }

cv::Mat read_colour_image(const std::string& path) { return read_image(path, cv::IMREAD_COLOR); }

void write_image(const cv::Mat& image, const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = !extension.empty() && cv::imencode(extension, image, bytes);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError(path, "", "cannot encode the image as " + extension);
  write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace osr::io
