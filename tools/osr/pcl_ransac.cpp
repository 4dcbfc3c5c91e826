#include "pcl_ransac.hpp"

#include <pcl/ModelCoefficients.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace osr::tools {

struct PclRansacBaseline::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  std::vector<std::size_t> grid_index;
};

PclRansacBaseline::PclRansacBaseline(const PointGrid& grid) : impl_(new Impl) {
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const auto& p = grid.points[k];
    if (!p.allFinite()) continue;
    impl_->cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    impl_->grid_index.push_back(k);
  }
}

PclRansacBaseline::~PclRansacBaseline() { delete impl_; }

std::vector<std::size_t> PclRansacBaseline::segment(double distance) const {
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(distance);
  seg.setInputCloud(impl_->cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  std::vector<std::size_t> out;
  out.reserve(inliers.indices.size());
  for (int i : inliers.indices) out.push_back(impl_->grid_index[static_cast<std::size_t>(i)]);
  return out;
}

std::vector<std::size_t> PclRansacBaseline::segment_with_normals(double distance, int k) const {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(impl_->cloud);
  estimation.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  estimation.setKSearch(k);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  estimation.compute(*normals);
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_NORMAL_PLANE);
  seg.setNormalDistanceWeight(0.02);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(distance);
  seg.setInputCloud(impl_->cloud);
  seg.setInputNormals(normals);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  std::vector<std::size_t> out;
  out.reserve(inliers.indices.size());
  for (int i : inliers.indices) out.push_back(impl_->grid_index[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace osr::tools
