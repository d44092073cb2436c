#pragma once
/// k-d tree over a point vector (nanoflann 1.4). Neighbours come back sorted by (squared distance, index),
/// so ties are broken the same way whatever the tree's internal layout.
#include "pcsd/core/types.hpp"

#include <memory>
#include <vector>

namespace pcsd {

struct Neighbor {
  Index index;
  double dist2;  ///< squared Euclidean distance to the query
};

class KdTree {
 public:
  /// Builds the tree. `points` is referenced, not copied: it must outlive the tree and not change.
  explicit KdTree(const Points& points);
  ~KdTree();
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  /// The k nearest points to q (fewer if the cloud is smaller), the query itself included if it is a point.
  void knn(const Vec3& q, std::size_t k, std::vector<Neighbor>& out) const;
  /// The nearest point to q, as knn(q, 1) answers it but without allocating (the ICP's inner loop).
  /// The cloud must not be empty.
  Neighbor nearest(const Vec3& q) const;
  /// Every point with ‖p − q‖ ≤ radius.
  void radius(const Vec3& q, double radius, std::vector<Neighbor>& out) const;
  /// How many points have ‖p − q‖ ≤ radius (the size of `radius`'s answer, without building it).
  std::size_t count(const Vec3& q, double radius) const;
  std::size_t size() const { return points_.size(); }
  const Points& points() const { return points_; }

 private:
  struct Impl;
  const Points& points_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pcsd
