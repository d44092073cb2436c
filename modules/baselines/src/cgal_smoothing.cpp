// The CGAL baselines: jet smoothing, bilateral smoothing, WLOP.
#include "pcsd/baselines/external.hpp"

#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/wlop_simplify_and_regularize_point_set.h>

#include <tuple>
#include <utility>
#include <vector>

namespace pcsd {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
#ifdef CGAL_LINKED_WITH_TBB
using Concurrency = CGAL::Parallel_tag;
#else
using Concurrency = CGAL::Sequential_tag;
#endif

std::vector<Point> to_cgal(const Points& p) {
  std::vector<Point> out;
  out.reserve(p.size());
  for (const Vec3& x : p) out.emplace_back(x.x(), x.y(), x.z());
  return out;
}
Points from_cgal(const std::vector<Point>& p) {
  Points out;
  out.reserve(p.size());
  for (const Point& x : p)
    if (std::isfinite(x.x()) && std::isfinite(x.y()) && std::isfinite(x.z())) out.emplace_back(x.x(), x.y(), x.z());
  return out;
}

}  // namespace

Points CgalJetDenoiser::denoise(const Cloud& noisy, const RunContext&) const {
  if (noisy.size() <= static_cast<std::size_t>(params_.k)) return noisy.points;
  std::vector<Point> pts = to_cgal(noisy.points);
  for (int it = 0; it < params_.iterations; ++it)
    CGAL::jet_smooth_point_set<Concurrency>(pts, static_cast<unsigned>(params_.k),
                                            CGAL::parameters::degree_fitting(static_cast<unsigned>(params_.degree))
                                                .degree_monge(static_cast<unsigned>(params_.degree)));
  Points out = from_cgal(pts);
  return out.size() == noisy.size() ? out : noisy.points;
}

Points CgalBilateralDenoiser::denoise(const Cloud& noisy, const RunContext&) const {
  if (noisy.size() <= static_cast<std::size_t>(std::max(params_.k, params_.normal_k))) return noisy.points;
  // The index rides along because mst_orient_normals reorders the range, and outputs keep the input's order.
  using Item = std::tuple<Point, Vector, std::size_t>;
  std::vector<Item> items;
  items.reserve(noisy.size());
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const Vec3& x = noisy.points[i];
    items.emplace_back(Point(x.x(), x.y(), x.z()), Vector(0, 0, 0), i);
  }
  const auto params = CGAL::parameters::point_map(CGAL::Nth_of_tuple_property_map<0, Item>())
                          .normal_map(CGAL::Nth_of_tuple_property_map<1, Item>());
  CGAL::jet_estimate_normals<Concurrency>(items, static_cast<unsigned>(params_.normal_k), params);
  // The sharpness weight exp(-(1 - n_i.n_j)^2 / ...) reads a flipped neighbour as a feature, so unoriented jet
  // normals make the filter keep noise as "edges"; a consistent orientation is what the method assumes.
  if (params_.orient) CGAL::mst_orient_normals(items, static_cast<unsigned>(params_.normal_k), params);
  for (int it = 0; it < params_.iterations; ++it)
    CGAL::bilateral_smooth_point_set<Concurrency>(items, static_cast<unsigned>(params_.k),
                                                  params.sharpness_angle(params_.sharpness_angle));
  Points out(noisy.size());
  for (const Item& item : items) {
    const Point& p = std::get<0>(item);
    out[std::get<2>(item)] = Vec3(p.x(), p.y(), p.z());
  }
  for (const Vec3& p : out)
    if (!p.allFinite()) return noisy.points;  // CGAL's smoothing can fail on degenerate input
  return out;
}

Points CgalWlopDenoiser::denoise(const Cloud& noisy, const RunContext& context) const {
  const KdTree tree(noisy.points);
  const double spacing = median_spacing(noisy.points, tree, context.threads);
  if (!(spacing > 0.0) || noisy.size() < 10) return noisy.points;
  std::vector<Point> pts = to_cgal(noisy.points), out;
  CGAL::wlop_simplify_and_regularize_point_set<Concurrency>(
      pts, std::back_inserter(out),
      CGAL::parameters::select_percentage(params_.select_percentage)
          .neighbor_radius(params_.radius * spacing)
          .number_of_iterations(static_cast<unsigned>(params_.iterations)));
  return from_cgal(out);
}

}  // namespace pcsd
