#include "pcsd/core/geometry.hpp"

#include "pcsd/core/error.hpp"
#include "pcsd/core/parallel.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pcsd {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

double median_spacing(const Points& points, const KdTree& tree, int threads) {
  if (points.size() < 2) return 0.0;
  constexpr std::size_t kNeighbours = 12;
  // Distances below this count as duplicates; relative to the cloud's size so it is scale-free.
  const double tiny = 1e-12 * std::max(1.0, BoundingBox::of(points).diagonal());
  std::vector<double> spacing(points.size(), -1.0);
  parallel_for(
      points.size(), threads,
      [&](std::size_t i) {
        std::vector<Neighbor> nn;
        for (std::size_t k = 2 * kNeighbours;; k *= 4) {
          tree.knn(points[i], k, nn);
          // Distinct positions only: duplicated points would otherwise halve the area per point.
          std::vector<Vec3> seen{points[i]};
          double r = 0.0;
          for (const Neighbor& n : nn) {
            const Vec3& q = points[n.index];
            if (std::any_of(seen.begin(), seen.end(), [&](const Vec3& s) { return (s - q).squaredNorm() <= tiny * tiny; }))
              continue;
            seen.push_back(q);
            r = std::sqrt(n.dist2);
            if (seen.size() == kNeighbours + 1) break;
          }
          const std::size_t distinct = seen.size() - 1;
          // Enough distinct neighbours, or the whole (small) cloud: use what there is.
          if (distinct == kNeighbours || nn.size() < k) {
            if (distinct > 0) spacing[i] = r * std::sqrt(3.14159265358979323846 / static_cast<double>(distinct));
            return;
          }
        }
      },
      256);
  spacing.erase(std::remove(spacing.begin(), spacing.end(), -1.0), spacing.end());
  return median(std::move(spacing));
}

Frame principal_frame(const Points& points, const std::vector<Index>& indices, const std::vector<double>& weights) {
  const std::size_t n = indices.empty() ? points.size() : indices.size();
  auto point = [&](std::size_t i) -> const Vec3& { return indices.empty() ? points[i] : points[indices[i]]; };
  auto weight = [&](std::size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  Frame frame;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    frame.centroid += weight(i) * point(i);
    total += weight(i);
  }
  if (!(total > 0.0)) return frame;
  frame.centroid /= total;
  Mat3 cov = Mat3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = point(i) - frame.centroid;
    cov.noalias() += weight(i) * d * d.transpose();
  }
  cov /= total;
  Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);  // ascending eigenvalues
  frame.axes.col(0) = eig.eigenvectors().col(2);
  frame.axes.col(1) = eig.eigenvectors().col(1);
  frame.axes.col(2) = frame.axes.col(0).cross(frame.axes.col(1));
  frame.eigenvalues = Vec3(eig.eigenvalues()(2), eig.eigenvalues()(1), eig.eigenvalues()(0));
  return frame;
}

std::size_t restore_implausible(Points& output, const Points& input, const BoundingBox& box, double margin,
                                bool one_per_input) {
  const Vec3 lo = box.min - Vec3::Constant(margin), hi = box.max + Vec3::Constant(margin);
  const auto plausible = [&](const Vec3& p) {
    return p.allFinite() && (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  };
  const std::size_t before = output.size();
  if (!one_per_input) {
    output.erase(std::remove_if(output.begin(), output.end(), [&](const Vec3& p) { return !plausible(p); }), output.end());
    return before - output.size();
  }
  PCSD_CHECK(output.size() == input.size(), "one output point per input point");
  std::size_t replaced = 0;
  for (std::size_t i = 0; i < output.size(); ++i)
    if (!plausible(output[i])) output[i] = input[i], ++replaced;
  return replaced;
}

}  // namespace pcsd
