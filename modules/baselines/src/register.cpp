#include "pcsd/baselines/register.hpp"

#include "pcsd/baselines/bilateral.hpp"
#include "pcsd/baselines/external.hpp"
#include "pcsd/baselines/mls.hpp"
#include "pcsd/baselines/nlm.hpp"
#include "pcsd/core/registry.hpp"

namespace pcsd {

void register_baselines() {
  auto& r = registry<Denoiser>();
  r.add<MlsDenoiser>("mls", "moving least squares: local plane + quadratic height fit, projection");
  r.add<BilateralDenoiser>("bilateral", "Fleishman et al. 2003 bilateral filter on points, robust normals");
  r.add<NlmDenoiser>("nlm", "point-cloud non-local means of local heights, ring descriptors");
#ifdef PCSD_WITH_PCL
  r.add<PclMlsDenoiser>("pcl_mls", "pcl::MovingLeastSquares (drops points with too few neighbours)");
#endif
#ifdef PCSD_WITH_CGAL
  r.add<CgalJetDenoiser>("cgal_jet", "CGAL::jet_smooth_point_set");
  r.add<CgalBilateralDenoiser>("cgal_bilateral", "CGAL::bilateral_smooth_point_set, jet normals");
  r.add<CgalWlopDenoiser>("cgal_wlop", "CGAL::wlop_simplify_and_regularize_point_set (resamples)");
#endif
}

}  // namespace pcsd
