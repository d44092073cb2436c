#pragma once
// A Laplacian that lives in test code only, to prove the plug-in path: one class, one registration
// line, one YAML name (README, "Add a Laplacian").
#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/knn_graph.hpp"
#include "pcsd/laplacian/laplacian.hpp"

#include <atomic>

namespace pcsd::test {

/// The random-walk-normalised kNN Laplacian: S = D − W with mass A = D, i.e. D⁻¹(D − W) φ = λ φ.
class RandomWalkLaplacian : public Laplacian {
 public:
  struct Params {
    int k = 10;
    template <class V>
    void visit(V& v) {
      v("k", k, "neighbours per point", config::between(1, 200));
    }
  };
  explicit RandomWalkLaplacian(const Params& p) : p_(p) {}
  LaplacianOperator build(const Eigen::Matrix3Xd& points) const override {
    ++calls;
    KnnGraphLaplacian::Params knn;
    knn.k = p_.k;
    LaplacianOperator op = KnnGraphLaplacian(knn).build(points);
    op.mass = op.stiffness.diagonal();  // the degrees
    return op;
  }
  static inline std::atomic<long> calls{0};

 private:
  Params p_;
};

/// Registers the test plug-ins once (call before looping over a registry).
inline void register_test_plugins() {
  static const bool done = [] {
    registry<Laplacian>().add<RandomWalkLaplacian>("random_walk", "random-walk-normalised kNN Laplacian (test plug-in)");
    return true;
  }();
  (void)done;
}

}  // namespace pcsd::test
