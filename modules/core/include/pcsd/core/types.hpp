#pragma once
/// Basic geometric types shared by every module.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace pcsd {

/// Index of a point in a cloud. 32 bits keep neighbour lists compact; readers reject larger clouds.
using Index = std::uint32_t;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// Vector3d is 24 bytes and not over-aligned, so std::vector needs no aligned allocator and its storage
/// maps directly onto an Eigen::Matrix3Xd (see as_matrix()).
using Points = std::vector<Vec3>;

/// A point cloud; normals are optional (empty, or one per point).
struct Cloud {
  Points points;
  Points normals;
  std::size_t size() const { return points.size(); }
  bool has_normals() const { return !normals.empty(); }
};

/// A triangle mesh (polygons are fan-triangulated by the readers).
struct Mesh {
  Points vertices;
  std::vector<std::array<Index, 3>> triangles;
};

/// x ↦ R x + t.
struct RigidTransform {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 operator()(const Vec3& x) const { return R * x + t; }
  RigidTransform inverse() const { return {R.transpose(), -(R.transpose() * t)}; }
  /// (this ∘ other)(x) = this(other(x)).
  RigidTransform operator*(const RigidTransform& other) const { return {R * other.R, R * other.t + t}; }
};

struct BoundingBox {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.array() <= max.array()).all(); }
  double largest_side() const { return empty() ? 0.0 : (max - min).maxCoeff(); }
  double diagonal() const { return empty() ? 0.0 : (max - min).norm(); }
  static BoundingBox of(const Points& points) {
    BoundingBox box;
    for (const Vec3& p : points) box.extend(p);
    return box;
  }
};

/// A read-only 3×n view of a point vector, for Eigen block operations.
inline Eigen::Map<const Eigen::Matrix3Xd> as_matrix(const Points& points) {
  return {points.empty() ? nullptr : points.front().data(), 3, static_cast<Eigen::Index>(points.size())};
}

}  // namespace pcsd
