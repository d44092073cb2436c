#include "pcsd/pipeline/sigma_check.hpp"

#include "pcsd/baselines/mls.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace pcsd {

double check_sigma(const Points& points, const KdTree& tree, double spacing, double sigma, int threads,
                   RunSummary* summary) {
  if (!(sigma > 0.0) || !(spacing > 0.0) || points.size() < 16) return sigma;
  // The default pilot (configs/default.yaml: robust MLS, σ-aware radius, three radii), whatever this run's
  // pilot is: the check is part of the estimate, and gives the same σ to every method.
  MlsDenoiser::Params p;
  p.scales = 3;
  const MlsDenoiser mls(p);
  // Every point is projected at each σ tried, so a large cloud is checked on a random subset of as many
  // points as the estimator samples, at the subset's own spacing: on a 50 000-point subset the check took
  // 4.3 s of a 33 s pcsd run at 10⁵ points, and one projection of 10⁶ points takes longer than a whole pcsd
  // run on them (which thins such a cloud itself, pipeline.thin). A thinned pilot's radius is larger, so
  // the subset reads two close sheets sooner than the whole cloud would, as the thinned pipeline does.
  constexpr std::size_t kCheckPoints = kNoiseSamples;
  Points subset;
  std::unique_ptr<KdTree> subset_tree;
  if (points.size() > kCheckPoints) {
    Rng rng(0xC4EC);
    const double keep = static_cast<double>(kCheckPoints) / static_cast<double>(points.size());
    for (const Vec3& x : points)
      if (rng.uniform() < keep) subset.push_back(x);
    subset_tree = std::make_unique<KdTree>(subset);
    spacing = median_spacing(subset, *subset_tree, threads);
    if (subset.size() < 16 || !(spacing > 0.0)) return sigma;
  }
  const Points& cloud = subset_tree ? subset : points;
  const KdTree& cloud_tree = subset_tree ? *subset_tree : tree;
  // The shape of what the pilot removes: its RMS over its robust scale (1.4826 × the median). Where the fit
  // follows one surface, the residual is the noise's normal part, Gaussian (1), with heavier tails where a
  // crease or a coarse model's misfit adds to it (above 1: the 300-cell survey's median is 1.10 with the true
  // σ given). Where σ̂ is so large that the fit spans two sheets (blades, a thin tube's two sides, both
  // closer than the fitting ball), each sheet's points are moved by about half the gap, to either side of
  // a surface between them, and the residual is a two-mode mixture, flatter than a Gaussian: ±1.2 of its
  // modes' sd apart the ratio is 0.86, ±0.75 apart 0.95.
  std::size_t read = 0;  // residuals the last reading took, reported for the estimate's
  auto shape = [&](double s) {
    std::vector<double> d = mls.displacements(cloud, cloud_tree, spacing, s, threads);
    read = d.size();
    if (d.size() < 16) return 1.0;
    double ss = 0.0;
    for (double v : d) ss += v * v;
    const double rms = std::sqrt(ss / static_cast<double>(d.size()));
    const double robust = 1.4826 * median(std::move(d));
    return robust > 0.0 ? rms / robust : 1.0;
  };
  // Below kTrigger the fit spans two sheets. With the true σ given, no cell of the survey (50 CGAL models at
  // 0.1–4% of their size) reads below 0.869; at σ̂ five read 0.78–0.856, all with σ̂ = 1.6–3.1σ: three
  // come back above their input's MSE, the other two at 0.78× and 0.89× (docs/results.md).
  constexpr double kTrigger = 0.86;
  // Lowered, σ stops where the residual is as Gaussian as a sound cell's (a mixture ±0.75 sd apart).
  constexpr double kTarget = 0.95;
  constexpr double kStep = 0.8;
  constexpr int kSteps = 6;  // down to 0.26 σ̂
  const double at_estimate = shape(sigma);
  if (summary) {
    summary->set("sigma_check.shape", at_estimate);
    summary->set("sigma_check.points", static_cast<long long>(read));
  }
  if (at_estimate >= kTrigger) return sigma;
  double prev_s = sigma, prev_q = at_estimate, s = sigma, q = at_estimate;
  for (int k = 1; k <= kSteps; ++k) {
    prev_s = s, prev_q = q;
    s *= kStep;
    q = shape(s);
    if (q >= kTarget) {
      // log-linear in σ between the last two steps, as the estimator reads its width test (at_width)
      const double u = q > prev_q ? std::clamp((kTarget - prev_q) / (q - prev_q), 0.0, 1.0) : 1.0;
      s = prev_s * std::pow(s / prev_s, u);
      break;
    }
  }
  if (summary) summary->set("sigma_check.lowered_from", sigma);
  return s;
}

}  // namespace pcsd
