#include "osr/cloud/point_neighbours.hpp"

#include <nanoflann.hpp>
#include <utility>

namespace osr::cloud {

// nanoflann's dataset adaptor over a compact copy of the indexed points.
struct PointNeighbours::Impl {
  std::vector<Eigen::Vector3f> points;  // the indexed points
  std::vector<std::size_t> grid_index;  // their grid indices
  // Scratch of the queries (a PointNeighbours is used from one thread at a time).
  mutable std::vector<std::uint32_t> knn_index;
  mutable std::vector<float> knn_dist2;
  mutable std::vector<std::pair<std::uint32_t, float>> found;

  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t k, std::size_t dim) const { return points[k][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }

  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Impl>, Impl,
                                                   3, std::uint32_t>;
  std::unique_ptr<Tree> tree;
};

PointNeighbours::PointNeighbours(const PointGrid& grid, const std::vector<char>* use)
    : impl_(std::make_unique<Impl>()) {
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!grid.points[k].allFinite() || (use && !(*use)[k])) continue;
    impl_->points.push_back(grid.points[k]);
    impl_->grid_index.push_back(k);
  }
  impl_->tree =
      std::make_unique<Impl::Tree>(3, *impl_, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  impl_->tree->buildIndex();
}

PointNeighbours::~PointNeighbours() = default;

std::size_t PointNeighbours::size() const { return impl_->points.size(); }

float PointNeighbours::nearest(const Eigen::Vector3f& x, int k,
                               std::vector<std::size_t>& out) const {
  out.clear();
  if (k <= 0 || impl_->points.empty()) return 0;
  impl_->knn_index.resize(static_cast<std::size_t>(k));
  impl_->knn_dist2.resize(static_cast<std::size_t>(k));
  const std::size_t n = impl_->tree->knnSearch(x.data(), static_cast<std::size_t>(k),
                                               impl_->knn_index.data(), impl_->knn_dist2.data());
  for (std::size_t q = 0; q < n; ++q) out.push_back(impl_->grid_index[impl_->knn_index[q]]);
  return n > 0 ? impl_->knn_dist2[n - 1] : 0.0f;
}

void PointNeighbours::within(const Eigen::Vector3f& x, float radius,
                             std::vector<std::size_t>& out) const {
  out.clear();
  if (impl_->points.empty()) return;
  nanoflann::SearchParams params;
  params.sorted = false;
  impl_->found.clear();
  impl_->tree->radiusSearch(x.data(), radius * radius, impl_->found, params);
  for (const auto& [q, d2] : impl_->found) out.push_back(impl_->grid_index[q]);
}

}  // namespace osr::cloud
