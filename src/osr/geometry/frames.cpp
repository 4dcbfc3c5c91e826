#include "osr/geometry/frames.hpp"

#include <cstddef>

namespace osr::geometry {
namespace {

struct FrameNames {
  std::string_view name;
  std::string_view symbol;
};

constexpr std::array<FrameNames, kAllFrames.size()> kNames = {{
    {"world", "Σw"},
    {"robot", "Σr"},
    {"lrf", "Σl"},
    {"left_camera", "Σcl"},
    {"right_camera", "Σcr"},
    {"left_screen", "Σsl"},
    {"right_screen", "Σsr"},
    {"right_hand", "Σhr"},
    {"right_hand_screen", "Σhsr"},
}};

}  // namespace

std::string_view frame_name(Frame frame) { return kNames[static_cast<std::size_t>(frame)].name; }

std::string_view frame_symbol(Frame frame) {
  return kNames[static_cast<std::size_t>(frame)].symbol;
}

std::optional<Frame> frame_from_name(std::string_view name) {
  for (Frame frame : kAllFrames) {
    if (frame_name(frame) == name) return frame;
  }
  return std::nullopt;
}

}  // namespace osr::geometry
