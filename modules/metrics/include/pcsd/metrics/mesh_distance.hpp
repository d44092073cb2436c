#pragma once
/// Exact point-to-surface distance: closest point on any triangle of a mesh, through a bounding-volume
/// hierarchy over the triangles.
#include "pcsd/core/types.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace pcsd {

/// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection, §5.1.5);
/// degenerate triangles fall back to their edges.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class MeshDistance {
 public:
  /// Builds the hierarchy (the mesh is copied; it needs at least one triangle).
  explicit MeshDistance(const Mesh& mesh);

  struct Closest {
    double dist2 = 0.0;  ///< squared distance to the surface
    Vec3 point = Vec3::Zero();
    Index triangle = 0;
  };
  Closest closest(const Vec3& q) const;
  std::size_t triangle_count() const { return a_.size(); }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1;  ///< children (inner node), or -1 (leaf)
    int first = 0, count = 0;   ///< range in order_ (leaf)
  };
  int build(int first, int count, std::vector<Vec3>& centroids);
  std::vector<Node> nodes_;
  std::vector<Index> order_;
  Points a_, b_, c_;
};

}  // namespace pcsd
