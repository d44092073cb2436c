// Contracts every registered implementation must meet. They loop over the registries, so an
// implementation is tested by registering it — including the test plug-in of support/plugins.hpp.
#include "pcsd/aggregation/aggregation.hpp"
#include "pcsd/core/denoiser.hpp"
#include "pcsd/core/random.hpp"
#include "pcsd/laplacian/spectral_basis.hpp"
#include "pcsd/pipeline/builtins.hpp"
#include "pcsd/sampling/seed_sampler.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"
#include "pcsd/similarity/patch_matcher.hpp"
#include "pcsd/support/support.hpp"
#include "support/plugins.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <set>

using namespace pcsd;

namespace {

void setup() {
  register_builtins();
  test::register_test_plugins();
}
const YAML::Node kDefaults(YAML::NodeType::Map);
constexpr double kNoLimit = std::numeric_limits<double>::infinity();

/// A curved, asymmetric patch z = f(x, y) over the unit disc, so the alignment is unique.
Points curved_patch(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  Points p;
  while (p.size() < n) {
    const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    if (x * x + y * y > 1) continue;
    p.emplace_back(x, y, 0.3 * x * x - 0.2 * y * y + 0.15 * x * y + 0.1 * x * x * x);
  }
  return p;
}

Eigen::Matrix3Xd columns(const Points& p) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = p[i];
  return m;
}

}  // namespace

TEST_CASE("contract: every matcher recovers rotations up to 30° and translations of a curved patch", "[contract][similarity]") {
  setup();
  const Points ref = curved_patch(300, 1);
  struct Motion {
    double degrees;
    Vec3 axis, shift;
  };
  const Motion motions[] = {{0, Vec3::UnitZ(), Vec3(5.2, -0.1, 0.05)}, {12, Vec3(1, 2, 3), Vec3(-4.7, 0.1, 0.2)},
                            {30, Vec3(0, 0, 1), Vec3(0.5, 5.4, -0.3)}, {25, Vec3(1, -1, 0.5), Vec3(0, 0, 5.4)},
                            {30, Vec3(-2, 1, 1), Vec3(4.1, 3.1, 0.1)}};
  for (const std::string& name : registry<PatchMatcher>().names())
    for (const char* init : {"mean", "pca"})
      for (const bool resampled : {false, true})
        for (const Motion& mo : motions) {
          INFO(name << " init=" << init << " resampled=" << resampled << " angle=" << mo.degrees);
          const Eigen::AngleAxisd rot(mo.degrees * 3.14159265358979 / 180, mo.axis.normalized());
          // The candidate is the reference moved away (far enough that per-point surface fits over the
          // whole cloud see one surface each); resampled: another sampling of the surface, with noise.
          Rng rng(7);
          Points cloud = ref;
          for (const Vec3& x : resampled ? curved_patch(300, 99) : ref)
            cloud.push_back(rot * x + mo.shift + (resampled ? Vec3(0.002 * rng.normal3()) : Vec3::Zero()));
          std::vector<Index> ri, ci;
          for (Index i = 0; i < 300; ++i) ri.push_back(i), ci.push_back(300 + i);
          YAML::Node params(YAML::NodeType::Map);
          params["init"] = init;
          params["max_iterations"] = 100;
          const auto matcher = registry<PatchMatcher>().create(name, params);
          const KdTree tree(cloud);
          const auto model = matcher->prepare_cloud(cloud, tree, 0.002, 1);
          const auto reference = matcher->prepare(*model, ri);
          const Alignment a = matcher->align(*model, *reference, ci, kNoLimit);
          CHECK(a.converged);
          // Where the moved patch lands against where it belongs (the patch is 2 wide). A resampled noisy
          // copy may slide ~1–2% along this gently curved surface at no cost in surface distance.
          double rms = 0.0;
          for (const Vec3& x : ref) rms += (a.transform(rot * x + mo.shift) - x).squaredNorm();
          rms = std::sqrt(rms / static_cast<double>(ref.size()));
          CHECK(rms < (resampled ? 0.05 : 1e-5));
          CHECK(a.distance < (resampled ? 0.004 : 1e-5));  // noise 0.002 on the resampled copy
        }
}

TEST_CASE("contract: every matcher's alignment is the same whatever the cloud's units", "[contract][similarity]") {
  setup();
  // Power-of-two scales are exact in floating point, so a matcher without a length hidden in its
  // constants returns the same rotation and the translation and distance scaled. The quadratic matcher
  // once damped its rotation steps by the mean of a diagonal that mixed lengths with plain numbers: at
  // 2⁻²⁰ the rotation barely moved from its first guess.
  const Points ref = curved_patch(300, 1);
  const Eigen::AngleAxisd rot(12 * 3.14159265358979 / 180, Vec3(1, 2, 3).normalized());
  const Vec3 shift(-4.7, 0.1, 0.2);
  Rng rng(7);
  Points base = ref;
  for (const Vec3& x : curved_patch(300, 99)) base.push_back(rot * x + shift + Vec3(0.002 * rng.normal3()));
  std::vector<Index> ri, ci;
  for (Index i = 0; i < 300; ++i) ri.push_back(i), ci.push_back(300 + i);
  for (const std::string& name : registry<PatchMatcher>().names()) {
    const auto matcher = registry<PatchMatcher>().create(name, kDefaults);
    auto align = [&](double s) {
      Points cloud = base;
      for (Vec3& x : cloud) x *= s;
      const KdTree tree(cloud);
      const auto model = matcher->prepare_cloud(cloud, tree, 0.002 * s, 1);
      return matcher->align(*model, *matcher->prepare(*model, ri), ci, kNoLimit);
    };
    const Alignment unit = align(1.0);
    for (const double s : {std::ldexp(1.0, -20), std::ldexp(1.0, 10)}) {
      INFO(name << " scale=" << s);
      const Alignment scaled = align(s);
      CHECK(scaled.converged == unit.converged);
      CHECK((scaled.transform.R - unit.transform.R).norm() < 1e-9);
      CHECK((scaled.transform.t / s - unit.transform.t).norm() < 1e-9 * shift.norm());
      CHECK(scaled.distance / s == Approx(unit.distance).epsilon(1e-9));
    }
  }
}

TEST_CASE("contract: every matcher's distance separates different shapes", "[contract][similarity]") {
  setup();
  const Points ref = curved_patch(300, 1);
  Points cloud = ref;
  Rng rng(2);
  for (int i = 0; i < 300; ++i) {  // a flat disc, away from the first patch
    double x, y;
    do x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    while (x * x + y * y > 1);
    cloud.emplace_back(x + 5.0, y, 0.0);
  }
  std::vector<Index> ri, ci;
  for (Index i = 0; i < 300; ++i) ri.push_back(i), ci.push_back(300 + i);
  for (const std::string& name : registry<PatchMatcher>().names()) {
    INFO(name);
    const auto matcher = registry<PatchMatcher>().create(name, kDefaults);
    const KdTree tree(cloud);
    const auto model = matcher->prepare_cloud(cloud, tree, 0.0, 1);
    const auto reference = matcher->prepare(*model, ri);
    CHECK(matcher->align(*model, *reference, ci, kNoLimit).distance > 0.02);
    CHECK(matcher->align(*model, *reference, ri, kNoLimit).distance < 1e-6);
  }
}

TEST_CASE("contract: every Laplacian is symmetric PSD with constant null vector and the sphere's spectrum", "[contract][laplacian]") {
  setup();
  const Points sphere = test::sphere(2000, 1.0, 3);
  for (const std::string& name : registry<Laplacian>().names()) {
    INFO(name);
    const LaplacianOperator op = registry<Laplacian>().create(name, kDefaults)->build(columns(sphere));
    const Eigen::MatrixXd S(op.stiffness);
    CHECK((S - S.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * S.cwiseAbs().maxCoeff());
    CHECK((S * Eigen::VectorXd::Ones(S.rows())).cwiseAbs().maxCoeff() <= 1e-9 * S.cwiseAbs().maxCoeff());
    if (op.mass.size()) CHECK(op.mass.minCoeff() > 0.0);
    // PSD in its inner product: the smallest generalized eigenvalue is 0 (up to round-off).
    SpectralSettings s;
    s.eigenvectors = 9;
    const SpectralBasis b = spectral_basis(op, s);
    CHECK(b.eigenvalues(0) >= -1e-8 * b.eigenvalues(8));
    CHECK(b.eigenvalues(0) <= 1e-6 * b.eigenvalues(8));
    // The unit sphere's Laplace–Beltrami eigenvalues are l(l + 1): 0, 2 (×3), 6 (×5); up to scale.
    const double l1 = b.eigenvalues.segment(1, 3).mean();
    for (int k = 1; k <= 3; ++k) CHECK(b.eigenvalues(k) == Approx(l1).epsilon(0.1));
    for (int k = 4; k <= 8; ++k) CHECK(b.eigenvalues(k) / l1 == Approx(3.0).epsilon(0.15));
  }
}

TEST_CASE("contract: every sampler's seeds are distinct and cover the cloud", "[contract][sampling]") {
  setup();
  const Points p = test::sphere(1500, 1.0, 4);
  const KdTree tree(p);
  const double r0 = 0.3;  // ≈ 34 points per patch
  for (const std::string& name : registry<SeedSampler>().names()) {
    INFO(name);
    const auto sampler = registry<SeedSampler>().create(name, kDefaults);
    // Feed back estimator weights as the pipeline does (eq. 6 around each seed).
    std::vector<double> sw(p.size(), 0.0), sw2(p.size(), 0.0);
    std::vector<Index> seeds;
    std::vector<Neighbor> nn;
    for (int round = 0; round < 10000; ++round) {
      const SeedState state{p, tree, r0, seeds, sw, sw2, 1, 2};
      const std::vector<Index> batch = sampler->next(state);
      if (batch.empty()) break;
      for (const Index s : batch) {
        tree.radius(p[s], r0, nn);
        for (const Neighbor& q : nn) {
          const double w = std::exp(-q.dist2 / (0.25 * r0 * r0));
          sw[q.index] += w, sw2[q.index] += w * w;
        }
        seeds.push_back(s);
      }
    }
    CHECK(std::set<Index>(seeds.begin(), seeds.end()).size() == seeds.size());
    std::size_t uncovered = 0;
    double patch_points = 0.0;
    for (const Vec3& x : p) {
      tree.radius(x, r0, nn);
      patch_points += static_cast<double>(nn.size()) / static_cast<double>(p.size());
      bool hit = false;
      for (const Neighbor& q : nn) hit = hit || std::find(seeds.begin(), seeds.end(), q.index) != seeds.end();
      uncovered += hit ? 0 : 1;
    }
    CHECK(uncovered == 0);
    // The defaults aim at about three estimates per point: within 4× of the 3·n/(points per patch) needed.
    CHECK(static_cast<double>(seeds.size()) <= 4.0 * 3.0 * static_cast<double>(p.size()) / patch_points);
  }
}

TEST_CASE("contract: every shrinkage fixes zero", "[contract][shrinkage]") {
  setup();
  Rng rng(5);
  Eigen::VectorXd oracle(20);
  for (Eigen::Index k = 0; k < 20; ++k) oracle(k) = rng.normal();
  for (const std::string& name : registry<Shrinkage>().names()) {
    INFO(name);
    const auto s = registry<Shrinkage>().create(name, kDefaults);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(20);
    CHECK(s->apply(zero, s->needs_oracle() ? &oracle : nullptr, Eigen::VectorXd::Ones(20)) == zero);
    CHECK(s->apply(zero, s->needs_oracle() ? &zero : nullptr, Eigen::VectorXd::Ones(20)) == zero);
  }
}

TEST_CASE("contract: every support estimator returns sorted columns that include the centre", "[contract][support]") {
  setup();
  // A roof: two planes meeting at a crease through the centre's neighbourhood.
  Points roof;
  Rng rng(6);
  for (int i = 0; i < 400; ++i) {
    const double x = 2 * rng.uniform() - 1, y = 2 * rng.uniform() - 1;
    roof.emplace_back(x, y, 0.5 * std::abs(x - 0.3) + 0.01 * rng.normal());
  }
  roof[0] = Vec3(0, 0, 0.15);
  for (const std::string& name : registry<SupportEstimator>().names()) {
    INFO(name);
    const auto s = registry<SupportEstimator>().create(name, kDefaults);
    const std::vector<Eigen::Index> keep = s->select(columns(roof), columns(roof), 0, 0.01);
    REQUIRE(!keep.empty());
    CHECK(std::is_sorted(keep.begin(), keep.end()));
    CHECK(std::adjacent_find(keep.begin(), keep.end()) == keep.end());
    CHECK(keep.front() == 0);
    CHECK(keep.back() < 400);
  }
}

TEST_CASE("contract: every aggregation weight is non-negative", "[contract][aggregation]") {
  setup();
  Rng rng(8);
  for (const std::string& name : registry<Aggregation>().names()) {
    INFO(name);
    const auto a = registry<Aggregation>().create(name, kDefaults);
    for (int i = 0; i < 1000; ++i) {
      EstimateInfo e;
      e.distance_to_centre = rng.uniform();
      e.patch_radius = rng.uniform();
      e.quality_normal = rng.uniform();
      e.quality_product = rng.uniform();
      e.density = 1 + 10 * rng.uniform();
      e.member_distance = rng.uniform();
      e.sigma = rng.uniform();
      e.in_reference = rng.uniform() < 0.5;
      const double w = a->weight(e);
      REQUIRE(std::isfinite(w));
      REQUIRE(w >= 0.0);
    }
  }
}

TEST_CASE("contract: every denoiser returns finite points and, at its defaults, lowers the error of a noisy sphere", "[contract][denoiser]") {
  setup();
  const Points clean = test::sphere(2000, 1.0, 12);
  const Points noisy = test::noisy(clean, 0.01, 13);
  const auto error = [](const Points& p) {
    double e = 0;
    for (const Vec3& x : p) e += std::pow(x.norm() - 1.0, 2);
    return e / static_cast<double>(p.size());
  };
  for (const std::string& name : registry<Denoiser>().names()) {
    INFO(name);
    const auto d = registry<Denoiser>().create(name, kDefaults);
    RunContext ctx;
    ctx.threads = 2;
    ctx.sigma = 0.01;
    const Points out = d->denoise(Cloud{noisy, {}}, ctx);
    if (d->keeps_points()) CHECK(out.size() == noisy.size());
    REQUIRE(out.size() > noisy.size() / 2);
    for (const Vec3& p : out) REQUIRE(p.allFinite());
    CHECK(error(out) < error(noisy));  // untuned defaults: better than the input, not more
  }
}
