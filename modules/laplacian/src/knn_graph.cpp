#include "pcsd/laplacian/knn_graph.hpp"

#include "pcsd/core/kdtree.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcsd {

LaplacianOperator KnnGraphLaplacian::build(const Eigen::Matrix3Xd& points) const {
  const Eigen::Index n = points.cols();
  Points pts(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) pts[static_cast<std::size_t>(i)] = points.col(i);
  const KdTree tree(pts);
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(params_.k) + 1, pts.size());
  std::vector<Neighbor> nn, nbrs(pts.size() * k);  // point i's neighbours at [i k, (i + 1) k)
  double mean_dist = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    tree.knn(pts[i], k, nn);
    std::copy(nn.begin(), nn.end(), nbrs.begin() + static_cast<std::ptrdiff_t>(i * k));
    for (const Neighbor& nb : nn)
      if (nb.index != i) mean_dist += std::sqrt(nb.dist2), ++count;
  }
  mean_dist = count ? mean_dist / static_cast<double>(count) : 0.0;
  const double h = params_.bandwidth * mean_dist;
  const double inv = h > 0.0 ? 1.0 / (2.0 * h * h) : 0.0;
  // Symmetrise by max(W, Wᵀ): each edge once per direction, the larger (here equal) weight kept.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(2 * pts.size() * k);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i * k; j < (i + 1) * k; ++j) {
      const Neighbor& nb = nbrs[j];
      if (nb.index == i) continue;
      const double w = std::exp(-nb.dist2 * inv);
      triplets.emplace_back(static_cast<int>(i), static_cast<int>(nb.index), w);
      triplets.emplace_back(static_cast<int>(nb.index), static_cast<int>(i), w);
    }
  Eigen::SparseMatrix<double> W(n, n);
  // Duplicates (an edge found from both ends) carry the same weight; keep one, i.e. max.
  W.setFromTriplets(triplets.begin(), triplets.end(), [](double a, double b) { return std::max(a, b); });
  return {graph_laplacian(W), {}};
}

}  // namespace pcsd
