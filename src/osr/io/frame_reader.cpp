#include "osr/io/frame_reader.hpp"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "osr/io/config_error.hpp"
#include "osr/io/image_files.hpp"

namespace osr::io {

namespace fs = std::filesystem;

struct FrameReader::Impl {
  std::string path;
  bool folder = false;
  std::vector<std::string> files;  // folder
  size_t next_file = 0;
  cv::VideoCapture video;
  cv::Mat pending;  // the frame read ahead (the first, read at opening)
  cv::Size size;

  bool read(cv::Mat& bgr) {
    if (folder) {
      if (next_file >= files.size()) return false;
      bgr = read_colour_image(files[next_file++]);
      return true;
    }
    try {
      return video.read(bgr) && !bgr.empty();
    } catch (const cv::Exception&) {
      return false;
    }
  }
};

FrameReader::FrameReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    m.folder = true;
    const fs::path img = fs::path(path) / "img";
    m.files = list_image_files(fs::is_directory(img, ec) ? img.string() : path);
  } else {
    if (!fs::is_regular_file(path, ec)) throw InputError(path, "", "no such video file or folder");
    bool opened = false;
    try {
      // FFmpeg only: letting OpenCV probe every backend wakes the camera ones (libdc1394,
      // libusb), which leak and fail the sanitizer build.
      opened = m.video.open(path, cv::CAP_FFMPEG);
    } catch (const cv::Exception&) {
      opened = false;
    }
    if (!opened) throw InputError(path, "", "not a video OpenCV can open");
  }
  if (!m.read(m.pending)) throw InputError(path, "", "holds no frame");
  if (m.pending.channels() == 1) cv::cvtColor(m.pending, m.pending, cv::COLOR_GRAY2BGR);
  m.size = m.pending.size();
}

FrameReader::~FrameReader() = default;
FrameReader::FrameReader(FrameReader&&) noexcept = default;
FrameReader& FrameReader::operator=(FrameReader&&) noexcept = default;

bool FrameReader::next(cv::Mat& bgr) {
  Impl& m = *impl_;
  if (!m.pending.empty()) {
    bgr = m.pending;
    m.pending = cv::Mat();
    return true;
  }
  if (!m.read(bgr)) return false;
  if (bgr.size() != m.size) {
    const std::string where = m.folder ? m.files[m.next_file - 1] : m.path;
    throw InputError(where, "",
                     "frame of another size than the first (" + std::to_string(m.size.width) + "×" +
                         std::to_string(m.size.height) + ")");
  }
  return true;
}

cv::Size FrameReader::frame_size() const { return impl_->size; }
const std::string& FrameReader::path() const { return impl_->path; }
bool FrameReader::is_folder() const { return impl_->folder; }
double FrameReader::fps() const { return impl_->folder ? 0.0 : impl_->video.get(cv::CAP_PROP_FPS); }

std::vector<cv::Rect2d> read_otb_groundtruth(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the ground-truth file");
  std::vector<cv::Rect2d> boxes;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    for (char& c : line)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream fields(line);
    std::vector<double> v;
    std::string token;
    while (fields >> token) {
      try {
        size_t used = 0;
        v.push_back(std::stod(token, &used));
        if (used != token.size()) v.clear(), v.resize(5);
      } catch (const std::exception&) {
        v.resize(5);
      }
      if (v.size() > 4) break;
    }
    if (v.empty()) continue;
    const std::string key = "line " + std::to_string(number);
    if (v.size() != 4) throw InputError(path, key, "expected four numbers x,y,w,h");
    if (!(v[2] > 0 && v[3] > 0)) throw InputError(path, key, "width and height must be > 0");
    boxes.emplace_back(v[0], v[1], v[2], v[3]);
  }
  if (boxes.empty()) throw InputError(path, "", "holds no box");
  return boxes;
}

std::optional<std::string> otb_groundtruth_path(const std::string& dir) {
  std::error_code ec;
  const fs::path p = fs::path(dir) / "groundtruth_rect.txt";
  if (fs::is_directory(dir, ec) && fs::is_regular_file(p, ec)) return p.string();
  return std::nullopt;
}

}  // namespace osr::io
