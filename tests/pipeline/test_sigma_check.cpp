#include "pcsd/core/error.hpp"
#include "pcsd/core/geometry.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/core/summary.hpp"
#include "pcsd/pipeline/run_config.hpp"
#include "pcsd/pipeline/sigma_check.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>
#include <variant>

using namespace pcsd;
using Catch::Contains;

namespace {

constexpr double kSigma = 0.004;

/// Two parallel noisy sheets of n points each, 6000 per unit square, `gap` × kSigma apart (σ ≈ 0.37
/// spacings). Fits wider than the gap read both sheets as one slab.
struct TwoSheets {
  Points points;
  KdTree tree;
  double spacing;
  explicit TwoSheets(double gap, std::size_t n = 6000)
      : points(make(gap, n)), tree(points), spacing(median_spacing(points, tree, 2)) {}
  static Points make(double gap, std::size_t n) {
    const double side = std::sqrt(static_cast<double>(n) / 6000.0);  // the same density at any n
    Points p = test::noisy(test::plane(n, side, 1), kSigma, 2);
    for (const Vec3& x : test::noisy(test::plane(n, side, 3), kSigma, 4)) p.push_back(x + Vec3(0.0, 0.0, gap * kSigma));
    return p;
  }
};

std::string sigma_line(const RunSummary& s) { return std::get<std::string>(*s.find("sigma")); }

}  // namespace

TEST_CASE("the σ check lowers an estimate that spans two sheets 4σ apart, and keeps the true σ", "[sigma_check]") {
  const TwoSheets sheets(4.0);
  const double estimate = estimate_noise_sigma(sheets.points, sheets.tree, 2, kNoiseSamples, sheets.spacing);
  INFO("estimate " << estimate / kSigma << "σ");
  REQUIRE(estimate > 2.0 * kSigma);  // the estimator's reading of the pair as one slab: what the check is for
  RunSummary summary;
  const double checked = check_sigma(sheets.points, sheets.tree, sheets.spacing, estimate, 2, &summary);
  INFO("checked " << checked / kSigma << "σ");
  CHECK(checked > 0.8 * kSigma);
  CHECK(checked < 1.6 * kSigma);
  CHECK(std::get<double>(*summary.find("sigma_check.shape")) < 0.86);
  CHECK(std::get<double>(*summary.find("sigma_check.lowered_from")) == estimate);
  // With the true σ the fits stay on their sheets: nothing to lower.
  CHECK(check_sigma(sheets.points, sheets.tree, sheets.spacing, kSigma, 2, nullptr) == kSigma);
  // The same on 1 thread: the check is as deterministic as the estimate. Not under the sanitizers
  // (PCSD_TEST_QUICK), where this repeat took 122 s of the case's 199 s: the same code on one thread.
  if (!std::getenv("PCSD_TEST_QUICK"))
    CHECK(check_sigma(sheets.points, sheets.tree, sheets.spacing, estimate, 1, nullptr) == checked);
}

TEST_CASE("a cloud of more than 20 000 points is checked on a subset, with the same verdict", "[sigma_check]") {
  const TwoSheets sheets(4.0, 15000);
  const double estimate = estimate_noise_sigma(sheets.points, sheets.tree, 2, kNoiseSamples, sheets.spacing);
  RunSummary summary;
  const double checked = check_sigma(sheets.points, sheets.tree, sheets.spacing, estimate, 2, &summary);
  // The shape is read at every point of the subset (about 20 000 of the 30 000), each of which has a fit.
  const long long read = std::get<long long>(*summary.find("sigma_check.points"));
  CHECK(read > 19500);
  CHECK(read < 20500);
  INFO("estimate " << estimate / kSigma << "σ, checked " << checked / kSigma << "σ");
  REQUIRE(estimate > 2.0 * kSigma);
  CHECK(checked > 0.8 * kSigma);
  CHECK(checked < 1.6 * kSigma);
  if (!std::getenv("PCSD_TEST_QUICK"))  // the sanitizer run keeps the true σ in the case above
    CHECK(check_sigma(sheets.points, sheets.tree, sheets.spacing, kSigma, 2, nullptr) == kSigma);
}

TEST_CASE("the σ check keeps the estimate on one surface: a sphere, a cube and a plane at 0.1–2% noise", "[sigma_check]") {
  for (int shape = 0; shape < 3; ++shape)
    for (double sigma : {0.001, 0.005, 0.02}) {
      const Points clean = shape == 0 ? test::sphere(8000, 0.5, 1) : shape == 1 ? test::cube(8000, 1.0, 1) : test::plane(8000, 1.0, 1);
      const Points noisy = test::noisy(clean, sigma, 2);
      const KdTree tree(noisy);
      const double spacing = median_spacing(noisy, tree, 2);
      const double estimate = estimate_noise_sigma(noisy, tree, 2, kNoiseSamples, spacing);
      RunSummary summary;
      INFO("shape " << shape << " sigma " << sigma);
      CHECK(check_sigma(noisy, tree, spacing, estimate, 2, &summary) == estimate);
      CHECK(std::get<double>(*summary.find("sigma_check.shape")) > 0.9);
      CHECK(std::get<long long>(*summary.find("sigma_check.points")) > 7900);  // every point, less any without a fit
      CHECK(summary.find("sigma_check.lowered_from") == nullptr);
    }
}

TEST_CASE("noise.check is a config switch: `pilot` by default, `none` keeps the estimate, others are refused", "[sigma_check][config]") {
  CHECK(RunConfig::load("").noise.check == "pilot");
  CHECK_THROWS_WITH(RunConfig::load("", {"noise.check=always"}), Contains("noise.check") && Contains("pilot"));
  // Half the sheets under the sanitizers (PCSD_TEST_QUICK): the same verdicts at the same density.
  const TwoSheets sheets(4.0, std::getenv("PCSD_TEST_QUICK") ? 3000 : 6000);
  for (const char* check : {"pilot", "none"}) {
    const RunConfig config = RunConfig::load("", {"method=mls", std::string("noise.check=") + check});
    RunSummary summary;
    denoise(config, Cloud{sheets.points, {}}, 2, &summary);
    INFO(check << ": " << sigma_line(summary));
    CHECK((sigma_line(summary).find("lowered by noise.check") != std::string::npos) == (std::string(check) == "pilot"));
  }
  // A method that never reads σ is not checked (the cost would be all it got): the MLS with a radius in
  // spacings and no robust cut-off.
  RunSummary plain;
  denoise(RunConfig::load("", {"method=mls", "mls.radius_units=spacing", "mls.robust=0"}), Cloud{sheets.points, {}}, 2, &plain);
  CHECK(plain.find("sigma_check.shape") == nullptr);
  CHECK(sigma_line(plain).find("(estimated)") != std::string::npos);
}
