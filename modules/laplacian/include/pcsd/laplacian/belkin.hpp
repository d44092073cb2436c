#pragma once
/// The point-cloud Laplace–Beltrami operator of Belkin, Sun & Wang (2009) in symmetric form:
/// K_pq = exp(−‖p − q‖²/4t) / (4πt²), t = h²/4, W_pq = a_p a_q K_pq over q within `support`·h,
/// S = diag(W1) − W, mass A = diag(a); S φ = λ A φ converges to the Laplace–Beltrami spectrum.
#include "pcsd/core/config.hpp"
#include "pcsd/laplacian/laplacian.hpp"

#include <string>

namespace pcsd {

class BelkinLaplacian : public Laplacian {
 public:
  struct Params {
    double bandwidth = 2.0;
    double support = 3.0;
    std::string area = "delaunay";
    int area_neighbours = 10;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("bandwidth", bandwidth, "h as a multiple of the mean 10-nearest-neighbour distance (Belkin: 2)", positive());
      v("support", support, "neighbours within support × h enter the kernel sum (Belkin: 3)", positive());
      v("area", area,
        "per-point area a_p: `delaunay`, a third of the star of p in a 2-D Delaunay triangulation of its "
        "neighbours projected on their tangent plane (Belkin's); `knn`, π r_k² / k",
        one_of({"delaunay", "knn"}));
      v("area_neighbours", area_neighbours, "k of the area rules", between(4, 64));
    }
  };
  explicit BelkinLaplacian(const Params& params) : params_(params) {}
  LaplacianOperator build(const Eigen::Matrix3Xd& points) const override;

 private:
  Params params_;
};

/// Area of the star of point 0 in the Delaunay triangulation of 2-D points (0 when degenerate).
double delaunay_star_area(const std::vector<Eigen::Vector2d>& points);

}  // namespace pcsd
