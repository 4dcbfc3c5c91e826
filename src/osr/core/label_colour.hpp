#pragma once
// The one colour of each point label, in every picture and in PLY files (RGB), so a floor or a
// bottle looks the same in `osr scan --png`, the simulator's quick-look and MeshLab.

#include <array>
#include <cstdint>

namespace osr {

// RGB of a Label: none grey, floor blue-grey, wall green, kerb tan, pedestrian white, clutter
// olive, litter object k one of six bright colours (cycling).
std::array<std::uint8_t, 3> label_rgb(std::uint32_t label);

}  // namespace osr
