#pragma once
/// Error figures of a denoised cloud against the reference surface (paper, Section 3).
#include "pcsd/core/types.hpp"
#include "pcsd/metrics/mesh_distance.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace pcsd {

struct EvalOptions {
  bool align = false;  ///< minimise over a rigid motion first (eq. 11), by ICP against the surface
  int threads = 1;
  /// Surface samples for the surface → points half of Chamfer and Hausdorff; 0 = max(10000, points).
  std::size_t surface_samples = 0;
  bool keep_distances = false;  ///< also return every point's squared distance (ErrorReport::squared)
};

struct ErrorReport {
  std::size_t points = 0;
  double mse = 0.0;            ///< eq. (11): mean squared point-to-surface distance
  double medsq = 0.0;          ///< median of the same squared distances
  double mean_distance = 0.0;  ///< mean (unsquared) point-to-surface distance
  /// ½ (mean_p d(p, S) + mean_s d(s, P)), unsquared; s = area-uniform samples of S (fixed seed).
  double chamfer = 0.0;
  double hausdorff = 0.0;      ///< max(max_p d(p, S), max_s d(s, P))
  bool aligned = false;
  RigidTransform alignment;    ///< applied to the points before measuring (identity unless aligned)
  std::vector<double> squared; ///< per point, after the alignment; only with EvalOptions::keep_distances
};

/// Calls f(name, value) for each figure of a report, in the order `pcsd eval --json` prints them.
template <class F>
void visit_figures(const ErrorReport& r, F&& f) {
  f("points", r.points);
  f("mse", r.mse);
  f("medsq", r.medsq);
  f("mean_distance", r.mean_distance);
  f("chamfer", r.chamfer);
  f("hausdorff", r.hausdorff);
  f("aligned", r.aligned);
}

/// Squared distance of every point to the surface.
std::vector<double> squared_distances(const Points& points, const MeshDistance& surface, int threads);

/// Residual maps as text: "x y z d" per line, d = √squared[i] (the point's distance to the surface).
std::string distance_table(const Points& points, const std::vector<double>& squared);

/// Rigid motion minimising the mean squared distance of the points to the surface (point-to-point ICP
/// on closest surface points; starts at identity, never increases the error).
RigidTransform align_to_surface(const Points& points, const MeshDistance& surface, int threads);

ErrorReport evaluate(const Points& points, const Mesh& reference, const EvalOptions& options = {});

/// n points uniformly distributed over the mesh's area, deterministic for a seed, and independent of the
/// noise functions' draws (metrics/noise.hpp) for the same seed.
Points sample_surface(const Mesh& mesh, std::size_t n, std::uint64_t seed);

}  // namespace pcsd
