#pragma once
/// What the ICP matchers share: iteration settings and initialisation.
#include "pcsd/core/config.hpp"
#include "pcsd/core/types.hpp"

#include <string>
#include <vector>

namespace pcsd {

struct IcpSettings {
  std::string init = "pca";
  int max_iterations = 30;
  double tolerance = 1e-5;
  int trial_iterations = 3;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("init", init,
      "`mean`: align the patch means, no rotation (the paper); `pca`: also try the four proper "
      "alignments of the patches' PCA frames and keep the best",
      one_of({"mean", "pca"}));
    v("max_iterations", max_iterations, "ICP iterations at most", between(1, 1000));
    v("tolerance", tolerance, "stop when the cost changes by less than this fraction", positive());
    v("trial_iterations", trial_iterations, "iterations run from each initial guess before the best is refined",
      between(1, 100));
  }
};

/// Initial guesses mapping `candidate` onto `reference`: the mean alignment first, then (init = pca) the
/// four rotations taking the candidate's PCA axes onto the reference's with determinant +1.
std::vector<RigidTransform> initial_transforms(const Points& reference, const Points& candidate,
                                               const std::string& init);

/// exp of the skew matrix of w (Rodrigues), for the small-rotation updates of Gauss–Newton ICP.
Mat3 rotation_from_vector(const Vec3& w);

}  // namespace pcsd
