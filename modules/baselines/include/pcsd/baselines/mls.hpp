#pragma once
/// Moving least squares (Levin 1998; as in PCL's MovingLeastSquares with a polynomial fit): at each point,
/// a weighted local plane, then a weighted quadratic height field over it; the point is projected onto
/// the fitted surface. The paper's pilot estimate (Algorithm 1, step 1) and one of its baselines.
#include "pcsd/core/config.hpp"
#include "pcsd/core/denoiser.hpp"

#include <limits>
#include <string>
#include <vector>

namespace pcsd {

class KdTree;

class MlsDenoiser : public Denoiser {
 public:
  struct Params {
    std::string neighbourhood = "radius";
    double radius = 4.5;
    std::string radius_units = "auto";
    int k = 30;
    int order = 2;
    int iterations = 1;
    double robust = 3.0;
    int scales = 1;
    double scale_growth = 1.25;
    double ici = 1.0;
    double ladder_min_noise = 0.2;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("neighbourhood", neighbourhood, "neighbours within `radius`, or the `k` nearest", one_of({"radius", "knn"}));
      v("radius", radius, "neighbourhood radius and Gaussian weight width h (weight exp(-d²/h²))", positive());
      v("radius_units", radius_units,
        "`auto`: h = radius × s × (σ/s)^(1/3), s the point spacing and σ the noise, the bias–variance balance of "
        "a quadric fit (falls back to `spacing` when σ is unknown); `spacing`: h = radius × s; `absolute`: model "
        "units",
        one_of({"auto", "spacing", "absolute"}));
      v("k", k, "neighbour count when neighbourhood = knn (h = distance to the k-th)", at_least(3));
      v("order", order, "1: project on the local plane; 2: on a quadratic height field over it", between(1, 2));
      v("iterations", iterations, "times the projection is repeated on its own output", between(1, 100));
      v("robust", robust,
        "if > 0 (and σ is known): the fit is reweighted by Tukey's biweight of each neighbour's residual, cut off at "
        "robust × σ (× half the first fit's residual scale where that exceeds σ), so points across a crease stop "
        "bending the surface; 0: plain least squares",
        at_least(0.0));
      v("scales", scales,
        "radii tried at each point: radius × scale_growth^j, j = 0 … scales − 1. With more than one (and σ known), "
        "each point is projected by the largest whose fitted height stays within ± ici standard deviations of every "
        "smaller radius's (LPA-ICI, Katkovnik et al.): wide where the surface is flat, the base radius at creases "
        "and fine detail; needs neighbourhood: radius",
        between(1, 16));
      v("scale_growth", scale_growth, "ratio of consecutive radii of `scales`",
        Range{1.0, std::numeric_limits<double>::infinity(), true, false});
      v("ici", ici, "half-width of the confidence intervals compared across `scales`, in standard deviations of "
        "each fitted height", positive());
      v("ladder_min_noise", ladder_min_noise,
        "`scales` apply only where σ is at least this × the median point spacing: on nearly clean coarse models an "
        "estimated σ is the shape's own misfit, which the wider fits would smooth away",
        non_negative());
    }
    void validate(const config::Section& s) const {
      if (scales > 1 && neighbourhood != "radius")
        s.fail("scales", "more than one scale needs neighbourhood: radius (a k-neighbourhood has no ladder of radii)");
    }
  };
  explicit MlsDenoiser(const Params& params) : params_(params) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;
  /// σ sets the radius (radius_units: auto), the robust cut-off and the ladder's intervals.
  bool uses_sigma() const override { return params_.radius_units == "auto" || params_.robust > 0.0 || params_.scales > 1; }
  /// iterations × the largest radius: each projection reads the points within it.
  double prepare_tiles(const Cloud& cloud, RunContext& context, std::string& why) const override;
  /// The (smallest) fit radius in model units for a cloud of this spacing (σ: context.sigma, 0 if unknown).
  double radius(double spacing, double sigma) const;
  /// How many radii of the ladder apply to a cloud of this spacing and σ (1: the base radius alone).
  int ladder(double spacing, double sigma) const;
  /// The largest radius a projection may use: radius × scale_growth^(ladder − 1).
  double largest_radius(double spacing, double sigma) const;
  /// For every point x of `points` (`tree` built on them), |x − its projection| along the normal of the
  /// projected cloud there, all points projected once at σ as denoise() does; points without a fit are
  /// left out. The σ check's residuals (sigma_check.hpp).
  std::vector<double> displacements(const Points& points, const KdTree& tree, double spacing, double sigma,
                                    int threads) const;

 private:
  Params params_;
};

}  // namespace pcsd
