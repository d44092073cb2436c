#include "pcsd/similarity/icp.hpp"

#include "pcsd/core/geometry.hpp"

#include <Eigen/Geometry>

namespace pcsd {

std::vector<RigidTransform> initial_transforms(const Points& reference, const Points& candidate,
                                               const std::string& init) {
  const Frame fr = principal_frame(reference), fc = principal_frame(candidate);
  std::vector<RigidTransform> out;
  out.push_back({Mat3::Identity(), fr.centroid - fc.centroid});
  if (init != "pca") return out;
  for (const double s0 : {1.0, -1.0})
    for (const double s1 : {1.0, -1.0}) {
      // Flipping two axes keeps the rotation proper: diag(s0, s1, s0·s1).
      const Vec3 flips(s0, s1, s0 * s1);
      RigidTransform T;
      T.R = fr.axes * flips.asDiagonal() * fc.axes.transpose();
      T.t = fr.centroid - T.R * fc.centroid;
      out.push_back(T);
    }
  return out;
}

Mat3 rotation_from_vector(const Vec3& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace pcsd
