#pragma once
/// Baselines from PCL and CGAL, built when found at configure time (PCSD_WITH_PCL, PCSD_WITH_CGAL).
#include "pcsd/core/config.hpp"
#include "pcsd/core/denoiser.hpp"

#include <string>

namespace pcsd {

#ifdef PCSD_WITH_PCL
/// pcl::MovingLeastSquares, polynomial order 2 (the paper's MLS). Drops points whose radius holds too few
/// neighbours, so the output can be smaller than the input.
class PclMlsDenoiser : public Denoiser {
 public:
  struct Params {
    double radius = 4.0;
    std::string radius_units = "spacing";
    int order = 2;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("radius", radius, "search radius (and Gaussian parameter √h² = radius, PCL's default)", positive());
      v("radius_units", radius_units, "`spacing` (× the point spacing) or `absolute`", one_of({"spacing", "absolute"}));
      v("order", order, "polynomial order of the fit", between(0, 3));
    }
  };
  explicit PclMlsDenoiser(const Params& p) : params_(p) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;
  bool keeps_points() const override { return false; }
  bool uses_sigma() const override { return false; }

 private:
  Params params_;
};
#endif

#ifdef PCSD_WITH_CGAL
/// CGAL::jet_smooth_point_set: projection onto a local jet (Monge form) fitted over k neighbours.
class CgalJetDenoiser : public Denoiser {
 public:
  struct Params {
    int k = 24;
    int iterations = 1;
    int degree = 2;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("k", k, "neighbours of each fit", between(6, 1000));
      v("iterations", iterations, "times the smoothing is applied", between(1, 100));
      v("degree", degree, "degree of the fitted jet and of the Monge form", between(1, 4));
    }
  };
  explicit CgalJetDenoiser(const Params& p) : params_(p) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;
  bool uses_sigma() const override { return false; }

 private:
  Params params_;
};

/// CGAL::bilateral_smooth_point_set (Huang et al. 2013, edge-aware), normals from jet_estimate_normals.
class CgalBilateralDenoiser : public Denoiser {
 public:
  struct Params {
    int k = 30;
    double sharpness_angle = 15.0;
    int iterations = 1;
    int normal_k = 18;
    bool orient = true;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("k", k, "neighbours", between(6, 1000));
      v("sharpness_angle", sharpness_angle, "normal deviation (degrees) above which a feature is kept", between(1.0, 90.0));
      v("iterations", iterations, "times the smoothing is applied", between(1, 100));
      v("normal_k", normal_k, "neighbours of the initial jet normal estimate", between(6, 1000));
      v("orient", orient, "orient the jet normals consistently (CGAL::mst_orient_normals) before smoothing");
    }
  };
  explicit CgalBilateralDenoiser(const Params& p) : params_(p) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;
  bool uses_sigma() const override { return false; }

 private:
  Params params_;
};

/// CGAL::wlop_simplify_and_regularize_point_set: a new, regularised point set (not one point per input).
class CgalWlopDenoiser : public Denoiser {
 public:
  struct Params {
    double select_percentage = 100.0;
    double radius = 4.0;
    int iterations = 35;
    template <class V>
    void visit(V& v) {
      using namespace config;
      v("select_percentage", select_percentage, "output points as a percentage of the input", between(1.0, 100.0));
      v("radius", radius, "neighbour radius, × the point spacing", positive());
      v("iterations", iterations, "WLOP iterations", between(1, 1000));
    }
  };
  explicit CgalWlopDenoiser(const Params& p) : params_(p) {}
  Points denoise(const Cloud& noisy, const RunContext& context) const override;
  bool uses_sigma() const override { return false; }
  bool keeps_points() const override { return false; }

 private:
  Params params_;
};
#endif

}  // namespace pcsd
