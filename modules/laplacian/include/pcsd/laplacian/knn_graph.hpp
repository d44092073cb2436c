#pragma once
/// Graph Laplacian of the symmetrised k-nearest-neighbour graph with Gaussian weights:
/// W_ij = exp(−‖x_i − x_j‖² / 2h²) on max(W, Wᵀ), L = D − W, the l2 inner product.
#include "pcsd/core/config.hpp"
#include "pcsd/laplacian/laplacian.hpp"

namespace pcsd {

class KnnGraphLaplacian : public Laplacian {
 public:
  struct Params {
    int k = 10;
    double bandwidth = 1.0;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("k", k, "neighbours per point", between(1, 200));
      v("bandwidth", bandwidth, "Gaussian width h as a multiple of the mean k-NN distance", positive());
    }
  };
  explicit KnnGraphLaplacian(const Params& params) : params_(params) {}
  LaplacianOperator build(const Eigen::Matrix3Xd& points) const override;

 private:
  Params params_;
};

}  // namespace pcsd
