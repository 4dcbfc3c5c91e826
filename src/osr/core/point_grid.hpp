#pragma once
// The organised point grid of a tilt scan (chapter §3.2, ALGORITHMS.md §5.4): I columns (LRF
// steps) × J rows (tilt scans), points in Σr, holes kept in place as NaN so that grid
// neighbours (Eq. 19–23) stay neighbours.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace osr {

// Point labels of simulated ground truth (the `label` field of scan.pcd).
enum Label : std::uint32_t {
  kLabelNone = 0,          // no return, or unknown
  kLabelFloor = 1,         // ground: asphalt, tiles
  kLabelWall = 2,          // shop walls and other vertical planes
  kLabelKerb = 3,          // kerb faces and tops
  kLabelClutter = 4,       // leaves, paper
  kLabelPedestrian = 5,    // moving occluders
  kLabelObjectBase = 100,  // litter object k of truth.json "objects" has label 100 + k
};

struct PointGrid {
  int width = 0;                        // I: points per row (LRF steps)
  int height = 0;                       // J: rows (tilt scans)
  std::vector<Eigen::Vector3f> points;  // row-major, index j·width + i; Σr metres; NaN = hole
  std::vector<std::uint32_t> labels;    // empty, or one Label per point (truth)

  PointGrid() = default;
  // A grid of the given size, all holes, without labels.
  PointGrid(int width, int height);

  std::size_t size() const { return points.size(); }
  bool has_labels() const { return !labels.empty(); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * width + i; }
  const Eigen::Vector3f& at(int i, int j) const { return points[index(i, j)]; }
  Eigen::Vector3f& at(int i, int j) { return points[index(i, j)]; }
  bool valid(int i, int j) const { return at(i, j).allFinite(); }
  std::size_t count_valid() const;
  // True when sizes agree: points.size() == width·height, labels empty or the same size.
  bool consistent() const;

  static Eigen::Vector3f hole() {
    return Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  }
};

}  // namespace osr
