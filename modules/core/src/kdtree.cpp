#include "pcsd/core/kdtree.hpp"

#include "pcsd/core/error.hpp"

#include <nanoflann.hpp>

#include <algorithm>

namespace pcsd {
namespace {

struct Adaptor {
  const Points& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][static_cast<Eigen::Index>(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 3, std::size_t>;

/// Collects radius hits straight into Neighbor records (nanoflann's own set uses pair<size_t, double>).
struct RadiusCollector {
  double radius2;
  std::vector<Neighbor>& out;
  void init() { out.clear(); }
  void clear() { out.clear(); }
  std::size_t size() const { return out.size(); }
  bool full() const { return true; }
  bool addPoint(double dist2, std::size_t index) {
    if (dist2 <= radius2) out.push_back({static_cast<Index>(index), dist2});
    return true;
  }
  double worstDist() const { return radius2; }
};

/// Counts radius hits without storing them.
struct RadiusCounter {
  double radius2;
  std::size_t hits = 0;
  void init() { hits = 0; }
  void clear() { hits = 0; }
  std::size_t size() const { return hits; }
  bool full() const { return true; }
  bool addPoint(double dist2, std::size_t) {
    if (dist2 <= radius2) ++hits;
    return true;
  }
  double worstDist() const { return radius2; }
};

constexpr std::size_t kBruteForceBelow = 64;

void sort_neighbors(std::vector<Neighbor>& v) {
  std::sort(v.begin(), v.end(), [](const Neighbor& a, const Neighbor& b) {
    return a.dist2 < b.dist2 || (a.dist2 == b.dist2 && a.index < b.index);
  });
}

}  // namespace

struct KdTree::Impl {
  Adaptor adaptor;
  Tree tree;
  explicit Impl(const Points& p) : adaptor{p}, tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    if (!p.empty()) tree.buildIndex();
  }
};

KdTree::KdTree(const Points& points) : points_(points), impl_(std::make_unique<Impl>(points)) {}
KdTree::~KdTree() = default;

void KdTree::knn(const Vec3& q, std::size_t k, std::vector<Neighbor>& out) const {
  out.clear();
  k = std::min(k, points_.size());
  if (k == 0) return;
  // Per-thread scratch: knn runs ~10⁶ times a run (kNN graphs of every group), mostly for small k.
  thread_local std::vector<std::size_t> idx;
  thread_local std::vector<double> d2;
  idx.resize(k), d2.resize(k);
  nanoflann::KNNResultSet<double, std::size_t> result(k);
  result.init(idx.data(), d2.data());
  impl_->tree.findNeighbors(result, q.data(), nanoflann::SearchParams());
  const std::size_t found = result.size();
  out.reserve(found);
  for (std::size_t i = 0; i < found; ++i) out.push_back({static_cast<Index>(idx[i]), d2[i]});
  sort_neighbors(out);
}

void KdTree::radius(const Vec3& q, double radius, std::vector<Neighbor>& out) const {
  out.clear();
  if (points_.empty() || !(radius >= 0)) return;
  RadiusCollector collector{radius * radius, out};
  impl_->tree.findNeighbors(collector, q.data(), nanoflann::SearchParams(32, 0.0f, false));
  sort_neighbors(out);
}

Neighbor KdTree::nearest(const Vec3& q) const {
  PCSD_CHECK(!points_.empty(), "nearest point of an empty cloud");
  if (points_.size() <= kBruteForceBelow) {
    // A patch-sized tree (ICP's reference) is answered faster by a scan than by a traversal.
    Neighbor best{0, (points_[0] - q).squaredNorm()};
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const double d2 = (points_[i] - q).squaredNorm();
      if (d2 < best.dist2) best = {static_cast<Index>(i), d2};
    }
    return best;
  }
  std::size_t index = 0;
  double dist2 = 0.0;
  nanoflann::KNNResultSet<double, std::size_t> result(1);
  result.init(&index, &dist2);
  impl_->tree.findNeighbors(result, q.data(), nanoflann::SearchParams());
  return {static_cast<Index>(index), dist2};
}

std::size_t KdTree::count(const Vec3& q, double radius) const {
  if (points_.empty() || !(radius >= 0)) return 0;
  RadiusCounter counter{radius * radius};
  impl_->tree.findNeighbors(counter, q.data(), nanoflann::SearchParams(32, 0.0f, false));
  return counter.hits;
}

}  // namespace pcsd
