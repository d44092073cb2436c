#pragma once
// Stages that live in test code only. The Laplacian proves the plug-in path: one class, one registration
// line, one YAML name (README, "Add a Laplacian"). The shrinkage is deliberately broken, so that the
// pipeline's handling of implausible estimates can be tested.
#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/knn_graph.hpp"
#include "pcsd/laplacian/laplacian.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"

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

/// Scales every coefficient by `factor`: with a large factor every point of a group moves by
/// (factor − 1) times its distance from the patch centroid, far beyond any plausible correction.
/// The default factor is 1 (the identity), so it passes the shrinkage contracts it is looped into.
class ScaleShrinkage : public Shrinkage {
 public:
  struct Params {
    double factor = 1.0;
    template <class V>
    void visit(V& v) {
      v("factor", factor, "multiplies every coefficient");
    }
  };
  explicit ScaleShrinkage(const Params& p) : p_(p) {}
  Eigen::VectorXd apply(const Eigen::VectorXd& noisy, const Eigen::VectorXd*, const Eigen::VectorXd&) const override {
    return p_.factor * noisy;
  }

 private:
  Params p_;
};

/// Registers the test plug-ins once (call before looping over a registry).
inline void register_test_plugins() {
  static const bool done = [] {
    registry<Laplacian>().add<RandomWalkLaplacian>("random_walk", "random-walk-normalised kNN Laplacian (test plug-in)");
    registry<Shrinkage>().add<ScaleShrinkage>("scale", "every coefficient times a factor (test plug-in)");
    return true;
  }();
  (void)done;
}

}  // namespace pcsd::test
