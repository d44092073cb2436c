#pragma once
/// What the ICP matchers share: iteration settings, initial guesses, the per-cloud surface model, the
/// per-reference search structure, and the try-every-guess-then-refine loop.
#include "pcsd/core/config.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/similarity/patch_matcher.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcsd {

struct IcpSettings {
  std::string init = "pca";
  int max_iterations = 30;
  double tolerance = 1e-5;
  int trial_iterations = 3;
  int curvature_neighbours = 16;
  std::string distance = "symmetric";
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
    v("curvature_neighbours", curvature_neighbours, "neighbours of the quadric fits giving normals and curvatures",
      between(6, 200));
    v("distance", distance,
      "eq. (1): `one_sided`, RMS over candidate points; `symmetric`, also over reference points against the "
      "aligned candidate, averaged",
      one_of({"one_sided", "symmetric"}));
  }
};

/// Initial guesses mapping `candidate` onto `reference`: the mean alignment first, then (init = pca) the
/// four rotations taking the candidate's PCA axes onto the reference's with determinant +1.
std::vector<RigidTransform> initial_transforms(const Points& reference, const Points& candidate,
                                               const std::string& init);

/// exp of the skew matrix of w (Rodrigues), for small-rotation updates.
Mat3 rotation_from_vector(const Vec3& w);

/// Per-point local surfaces (normal, principal frame and curvatures) of the phase's cloud.
struct SurfaceCloud : PatchMatcher::CloudModel {
  const Points& cloud;
  std::vector<LocalSurface> surface;
  double sigma;
  SurfaceCloud(const Points& c, std::vector<LocalSurface> s, double noise) : cloud(c), surface(std::move(s)), sigma(noise) {}
};

/// A reference patch's points and surfaces with a search tree; `origin` (its centroid) is where
/// rotations are linearised, so they stay well conditioned far from the coordinate origin.
struct SurfacePatch : PatchMatcher::Reference {
  Points points;
  std::vector<LocalSurface> surface;
  Vec3 origin = Vec3::Zero();
  double extent = 0.0;  ///< largest distance of a point from the origin
  std::unique_ptr<KdTree> tree;
};
std::unique_ptr<SurfacePatch> make_surface_patch(const SurfaceCloud& model, const std::vector<Index>& indices);

/// One ICP run's state.
struct IcpState {
  RigidTransform T;
  double cost = std::numeric_limits<double>::infinity();  ///< at the last transform evaluated
  bool converged = false;
  int iterations = 0;
  RigidTransform best_T;  ///< the transform with the lowest evaluated cost
  double best_cost = std::numeric_limits<double>::infinity();
};

/// Runs `step` (one ICP iteration: updates T, returns the cost at the transform it started from and sets
/// `small` when the step was negligible) from every initial guess for `trial_iterations`, refines the best
/// until it converges (a negligible step, a negligible change, or three steps without a new best), and
/// returns its best evaluated transform. Candidates whose trial cost is above (2·give_up_above)² are
/// returned unrefined and unconverged.
IcpState run_icp(const IcpSettings& settings, const std::vector<RigidTransform>& guesses, double give_up_above,
                 const std::function<double(IcpState&, bool& small)>& step);

/// The symmetric half of eq. (1): mean squared distance of the reference points to the aligned candidate,
/// each measured by `measure(point, foot sample, its surface rotated with the candidate)`.
double reverse_cost(const SurfaceCloud& model, const SurfacePatch& ref, const std::vector<Index>& candidate,
                    const RigidTransform& T,
                    const std::function<double(const Vec3&, const Vec3&, const LocalSurface&)>& measure);

}  // namespace pcsd
