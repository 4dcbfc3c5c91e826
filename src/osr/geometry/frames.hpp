#pragma once
// The coordinate frames of the chapter's Table 1, with the axis conventions of
// ALGORITHMS.md §1.1 (REP-103 body frames, optical camera frames).

#include <array>
#include <optional>
#include <string_view>

namespace osr::geometry {

enum class Frame {
  kWorld,            // Σw: x east/forward at start, y left, z up; origin on the ground.
  kRobot,            // Σr: x forward, y left, z up; on the ground under the head's pan axis.
  kLrf,              // Σl: x forward (URG step 384), y left, z up; scan plane z = 0.
  kLeftCamera,       // Σcl: optical frame, z along the optical axis, x right, y down.
  kRightCamera,      // Σcr: as Σcl.
  kLeftScreen,       // Σsl: image plane of the left camera, metres (Eq. 9) or pixels (Eq. 10).
  kRightScreen,      // Σsr: as Σsl.
  kRightHand,        // Σhr: x along the fingers, z out of the palm; origin at the wrist.
  kRightHandScreen,  // Σhsr: image plane of the right hand-eye camera.
};

inline constexpr std::array kAllFrames = {
    Frame::kWorld,       Frame::kRobot,       Frame::kLrf,
    Frame::kLeftCamera,  Frame::kRightCamera, Frame::kLeftScreen,
    Frame::kRightScreen, Frame::kRightHand,   Frame::kRightHandScreen};

// Machine name, as used in files and on the command line: "world", "robot", "lrf", …
std::string_view frame_name(Frame frame);
// The chapter's symbol: "Σw", "Σr", "Σl", "Σcl", "Σcr", "Σsl", "Σsr", "Σhr", "Σhsr".
std::string_view frame_symbol(Frame frame);
// Inverse of frame_name; nullopt for an unknown name.
std::optional<Frame> frame_from_name(std::string_view name);

}  // namespace osr::geometry
