#include "pcsd/laplacian/belkin.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace pcsd {
namespace {

constexpr double kPi = 3.14159265358979323846;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether d lies strictly inside the circumcircle of the counter-clockwise triangle (a, b, c).
bool in_circumcircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                     const Eigen::Vector2d& d) {
  const Eigen::Vector2d ad = a - d, bd = b - d, cd = c - d;
  const double det = ad.squaredNorm() * cross(bd, cd) - bd.squaredNorm() * cross(ad, cd) + cd.squaredNorm() * cross(ad, bd);
  return det > 0.0;
}

}  // namespace

double delaunay_star_area(const std::vector<Eigen::Vector2d>& pts) {
  // Bowyer–Watson on a few dozen points: a super-triangle, then each point carves the triangles whose
  // circumcircle holds it and re-triangulates the cavity.
  const std::size_t n = pts.size();
  if (n < 3) return 0.0;
  double span = 0.0;
  for (const auto& p : pts) span = std::max(span, (p - pts[0]).cwiseAbs().maxCoeff());
  if (!(span > 0.0)) return 0.0;
  std::vector<Eigen::Vector2d> v(pts);
  const double big = 100.0 * span;
  v.emplace_back(pts[0].x() - big, pts[0].y() - big);
  v.emplace_back(pts[0].x() + big, pts[0].y() - big);
  v.emplace_back(pts[0].x(), pts[0].y() + big);
  using Tri = std::array<std::size_t, 3>;
  std::vector<Tri> tris{{n, n + 1, n + 2}};
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::array<std::size_t, 2>> edges;
    std::vector<Tri> kept;
    for (const Tri& t : tris) {
      if (in_circumcircle(v[t[0]], v[t[1]], v[t[2]], v[i])) {
        for (int e = 0; e < 3; ++e) edges.push_back({t[e], t[(e + 1) % 3]});
      } else {
        kept.push_back(t);
      }
    }
    // Cavity boundary: edges that belong to exactly one removed triangle.
    for (std::size_t a = 0; a < edges.size(); ++a) {
      bool shared = false;
      for (std::size_t b = 0; b < edges.size() && !shared; ++b)
        shared = a != b && edges[a][0] == edges[b][1] && edges[a][1] == edges[b][0];
      if (!shared && cross(v[edges[a][1]] - v[edges[a][0]], v[i] - v[edges[a][0]]) > 0.0)
        kept.push_back({edges[a][0], edges[a][1], i});
    }
    tris.swap(kept);
  }
  double area = 0.0;
  for (const Tri& t : tris) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) continue;  // touches the super-triangle
    if (t[0] != 0 && t[1] != 0 && t[2] != 0) continue;
    area += 0.5 * std::abs(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]));
  }
  return area;
}

LaplacianOperator BelkinLaplacian::build(const Eigen::Matrix3Xd& points) const {
  const Eigen::Index n = points.cols();
  Points pts(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) pts[static_cast<std::size_t>(i)] = points.col(i);
  const KdTree tree(pts);
  std::vector<Neighbor> nn;

  // h = bandwidth × mean distance to the 10 nearest neighbours.
  double mean10 = 0.0;
  std::size_t count = 0;
  for (const Vec3& p : pts) {
    tree.knn(p, 11, nn);
    for (const Neighbor& q : nn)
      if (q.dist2 > 0.0) mean10 += std::sqrt(q.dist2), ++count;
  }
  mean10 = count ? mean10 / static_cast<double>(count) : 0.0;
  const double h = std::max(params_.bandwidth * mean10, 1e-300);
  const double t = h * h / 4.0;

  // Per-point area (the mass): Delaunay star in the tangent plane, or the kNN disc; a degenerate star
  // (all neighbours on a line) falls back to the disc rule. A collaborative patch holds copies of the same
  // point from overlapping members, nearly on top of each other: areas are computed among distinct
  // positions and each position's area is shared by the copies there, so no mass collapses to zero.
  const double same = 1e-3 * mean10;
  Eigen::VectorXd area(n);
  const std::size_t k = static_cast<std::size_t>(params_.area_neighbours);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 p = pts[static_cast<std::size_t>(i)];
    std::size_t copies = 0;
    std::vector<Index> idx;  // distinct positions around p (p's own copies excluded)
    for (std::size_t ask = 2 * k + 2;; ask *= 2) {
      tree.knn(p, ask, nn);
      copies = 0;
      idx.clear();
      for (const Neighbor& q : nn) {
        if (q.dist2 <= same * same) {
          ++copies;
          continue;
        }
        const Vec3& x = pts[q.index];
        if (std::none_of(idx.begin(), idx.end(), [&](Index j) { return (pts[j] - x).squaredNorm() <= same * same; }))
          idx.push_back(q.index);
        if (idx.size() == k) break;
      }
      if (idx.size() == k || nn.size() < ask) break;
    }
    if (idx.empty()) {  // every point coincides: any common value gives the same spectrum
      area(i) = 1.0;
      continue;
    }
    const double rk2 = (pts[idx.back()] - p).squaredNorm();
    double a = kPi * rk2 / static_cast<double>(idx.size() + 1);
    if (params_.area == "delaunay" && idx.size() >= 3) {
      std::vector<Index> around(idx);
      around.push_back(static_cast<Index>(i));
      const Frame f = principal_frame(pts, around);
      std::vector<Eigen::Vector2d> flat{Eigen::Vector2d::Zero()};
      for (const Index j : idx) {
        const Vec3 d = pts[j] - p;
        flat.emplace_back(d.dot(f.axes.col(0)), d.dot(f.axes.col(1)));
      }
      // A star far larger than the neighbours' disc means Bowyer–Watson was fooled by co-circular points.
      const double star = delaunay_star_area(flat) / 3.0;
      if (star > 0.0 && star < 2.0 * a) a = star;
    }
    area(i) = a / static_cast<double>(std::max<std::size_t>(copies, 1));
  }
  // W_pq = a_p a_q exp(−‖p − q‖²/4t) / (4πt²), symmetric by construction.
  std::vector<Eigen::Triplet<double>> triplets;
  const double norm = 1.0 / (4.0 * kPi * t * t);
  for (Eigen::Index i = 0; i < n; ++i) {
    tree.radius(pts[static_cast<std::size_t>(i)], params_.support * h, nn);
    for (const Neighbor& q : nn) {
      if (q.index == static_cast<Index>(i)) continue;
      triplets.emplace_back(static_cast<int>(i), static_cast<int>(q.index),
                            area(i) * area(q.index) * norm * std::exp(-q.dist2 / (4.0 * t)));
    }
  }
  Eigen::SparseMatrix<double> W(n, n);
  W.setFromTriplets(triplets.begin(), triplets.end());
  return {graph_laplacian(W), area};
}

}  // namespace pcsd
