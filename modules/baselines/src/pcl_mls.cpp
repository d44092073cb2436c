#include "pcsd/baselines/external.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

namespace pcsd {

Points PclMlsDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  double radius = params_.radius;
  if (params_.radius_units == "spacing") {
    const KdTree tree(noisy.points);
    radius *= median_spacing(noisy.points, tree, context.threads);
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr in(new pcl::PointCloud<pcl::PointXYZ>);
  in->reserve(noisy.size());
  for (const Vec3& p : noisy.points) in->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(in);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setSearchRadius(radius);
  mls.setSqrGaussParam(radius * radius);
  mls.setPolynomialOrder(params_.order);
  mls.setComputeNormals(false);
  mls.setNumberOfThreads(static_cast<unsigned>(context.threads));
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  Points result;
  result.reserve(out.size());
  for (const auto& p : out)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) result.emplace_back(p.x, p.y, p.z);  // PCL can emit NaN
  if (context.summary) {
    context.summary->set("pcl_mls.radius", radius);
    context.summary->set("pcl_mls.dropped", static_cast<long long>(noisy.size()) - static_cast<long long>(result.size()));
  }
  return result;
}

}  // namespace pcsd
