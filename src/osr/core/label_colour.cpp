#include "osr/core/label_colour.hpp"

#include "osr/core/point_grid.hpp"

namespace osr {

std::array<std::uint8_t, 3> label_rgb(std::uint32_t label) {
  static constexpr std::array<std::array<std::uint8_t, 3>, 6> kObjects = {
      {{230, 40, 40}, {255, 140, 0}, {220, 0, 200}, {0, 200, 230}, {255, 230, 0}, {140, 90, 255}}};
  if (label == kLabelNone) return {110, 110, 110};
  if (label == kLabelFloor) return {90, 120, 170};
  if (label == kLabelWall) return {60, 170, 80};
  if (label == kLabelKerb) return {170, 140, 110};
  if (label == kLabelPedestrian) return {255, 255, 255};
  if (label < kLabelObjectBase) return {200, 200, 60};  // clutter, and labels to come
  return kObjects[(label - kLabelObjectBase) % kObjects.size()];
}

}  // namespace osr
