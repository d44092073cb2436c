#include "pcsd/metrics/mesh_distance.hpp"

#include "pcsd/core/error.hpp"

#include <algorithm>
#include <limits>

namespace pcsd {
namespace {

Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

constexpr int kLeafSize = 4;

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double denom = d1 - d3;
    if (denom > 0) return a + (d1 / denom) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double denom = d2 - d6;
    if (denom > 0) return a + (d2 / denom) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double denom = (d4 - d3) + (d5 - d6);
    if (denom > 0) return b + ((d4 - d3) / denom) * (c - b);
  }
  const double denom = va + vb + vc;
  if (denom > 0 && std::isfinite(denom)) {
    const double v = vb / denom, w = vc / denom;
    return a + v * ab + w * ac;
  }
  // Degenerate (collinear or repeated) corners: the closest point lies on an edge.
  const Vec3 e[3] = {closest_on_segment(p, a, b), closest_on_segment(p, b, c), closest_on_segment(p, c, a)};
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if ((e[i] - p).squaredNorm() < (e[best] - p).squaredNorm()) best = i;
  return e[best];
}

MeshDistance::MeshDistance(const Mesh& mesh) {
  if (mesh.triangles.empty()) throw InputError("reference mesh has no triangles");
  const std::size_t n = mesh.triangles.size();
  a_.reserve(n), b_.reserve(n), c_.reserve(n);
  std::vector<Vec3> centroids(n);
  for (std::size_t t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    for (const Index v : tri)
      if (v >= mesh.vertices.size()) throw InputError("reference mesh: a triangle refers to a missing vertex");
    a_.push_back(mesh.vertices[tri[0]]), b_.push_back(mesh.vertices[tri[1]]), c_.push_back(mesh.vertices[tri[2]]);
    centroids[t] = (a_[t] + b_[t] + c_[t]) / 3.0;
  }
  order_.resize(n);
  for (std::size_t t = 0; t < n; ++t) order_[t] = static_cast<Index>(t);
  nodes_.reserve(2 * n / kLeafSize + 2);
  build(0, static_cast<int>(n), centroids);
}

int MeshDistance::build(int first, int count, std::vector<Vec3>& centroids) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, cbox;
  for (int i = first; i < first + count; ++i) {
    const Index t = order_[static_cast<std::size_t>(i)];
    box.extend(a_[t]), box.extend(b_[t]), box.extend(c_[t]);
    cbox.extend(centroids[t]);
  }
  nodes_[static_cast<std::size_t>(id)].box = box;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(id)].first = first;
    nodes_[static_cast<std::size_t>(id)].count = count;
    return id;
  }
  int axis = 0;
  cbox.sizes().maxCoeff(&axis);
  const int half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count,
                   [&](Index l, Index r) { return centroids[l][axis] < centroids[r][axis]; });
  const int left = build(first, half, centroids);
  const int right = build(first + half, count - half, centroids);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

MeshDistance::Closest MeshDistance::closest(const Vec3& q) const {
  Closest best;
  best.dist2 = std::numeric_limits<double>::infinity();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (node.box.squaredExteriorDistance(q) >= best.dist2) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Index t = order_[static_cast<std::size_t>(i)];
        const Vec3 c = closest_point_on_triangle(q, a_[t], b_[t], c_[t]);
        const double d2 = (c - q).squaredNorm();
        if (d2 < best.dist2) best = {d2, c, t};
      }
      continue;
    }
    // Visit the nearer child first (pushed last).
    const Node& l = nodes_[static_cast<std::size_t>(node.left)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    const bool left_first = l.box.squaredExteriorDistance(q) <= r.box.squaredExteriorDistance(q);
    stack[top++] = left_first ? node.right : node.left;
    stack[top++] = left_first ? node.left : node.right;
  }
  return best;
}

}  // namespace pcsd
