#include "pcsd/core/geometry.hpp"
#include "pcsd/core/io.hpp"
#include "pcsd/core/kdtree.hpp"
#include "pcsd/core/local_fit.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/noise.hpp"
#include "support/files.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

using namespace pcsd;

namespace {

/// Noise seeds 1–3; the sanitizer run (PCSD_TEST_QUICK) takes seed 1 only: the same code on the same data.
std::vector<std::uint64_t> noise_seeds() {
  return std::getenv("PCSD_TEST_QUICK") ? std::vector<std::uint64_t>{1} : std::vector<std::uint64_t>{1, 2, 3};
}

/// The estimate on a CGAL mesh's vertices with noise at `level` × its largest side is within 20%, each seed.
void check_vertices(const char* name, double level) {
  const Mesh mesh = io::read_mesh(test::data_file(std::string("meshes/") + name + ".off"));
  const double sigma = level * BoundingBox::of(mesh.vertices).largest_side();
  for (const std::uint64_t seed : noise_seeds()) {
    const Points noisy = add_gaussian_noise(mesh.vertices, sigma, seed);
    const KdTree tree(noisy);
    const double estimate = estimate_noise_sigma(noisy, tree, 2);
    INFO(name << " sigma " << sigma << " seed " << seed << " estimate " << estimate);
    CHECK(estimate == Approx(sigma).epsilon(0.2));
  }
}

}  // namespace

TEST_CASE("the noise estimate is within 20% on a sphere, a cube and a plane, from nearly clean (σ = 0.1% of the size) to 2%", "[noise]") {
  for (int shape = 0; shape < 3; ++shape)
    for (double sigma : {0.001, 0.0025, 0.005, 0.01, 0.02}) {
      const Points clean = shape == 0 ? test::sphere(8000, 0.5, 1) : shape == 1 ? test::cube(8000, 1.0, 1) : test::plane(8000, 1.0, 1);
      const Points noisy = test::noisy(clean, sigma, 2);
      const KdTree tree(noisy);
      const double estimate = estimate_noise_sigma(noisy, tree, 2);
      INFO("shape " << shape << " sigma " << sigma << " estimate " << estimate);
      CHECK(estimate == Approx(sigma).epsilon(0.2));
      // A caller that has measured the spacing (pcsd denoise, which hands it on to the method) gets the
      // same estimate; a different spacing moves it.
      const double spacing = median_spacing(noisy, tree, 2);
      CHECK(estimate_noise_sigma(noisy, tree, 2, kNoiseSamples, spacing) == estimate);
      if (shape == 0 && sigma == 0.01) CHECK(estimate_noise_sigma(noisy, tree, 2, kNoiseSamples, 3 * spacing) != estimate);
    }
}

TEST_CASE("the noise estimate stays within 25% on a densely sampled model where σ exceeds the point spacing", "[noise][data]") {
  // 10⁵ area-uniform samples of elephant.off with 1% noise: σ ≈ 1.9 spacings. A ball of a few spacings
  // truncates such noise, and the estimate once came out at a third of σ here (−64%).
  const Mesh elephant = io::read_mesh(test::data_file("meshes/elephant.off"));
  const Points clean = sample_surface(elephant, 100000, 1);
  const double sigma = 0.01 * BoundingBox::of(clean).largest_side();
  const Points noisy = add_gaussian_noise(clean, sigma, 1);
  const KdTree tree(noisy);
  const double estimate = estimate_noise_sigma(noisy, tree, 2);
  INFO("sigma " << sigma << " estimate " << estimate);
  CHECK(estimate == Approx(sigma).epsilon(0.25));
}

TEST_CASE("the noise estimate is within 20% on fandisk, bunny and mech-holes-shark at Table 1's three levels", "[noise][data]") {
  // Table 1's σ on fandisk (three noise seeds), the same relative levels (0.5, 1, 2% of the largest side)
  // on two other CGAL models. Mesh vertices, as the harness uses them. The sanitizer run (PCSD_TEST_QUICK)
  // takes one seed: the same code on the same data, at a third of its ~9 instrumented minutes.
  const std::vector<std::uint64_t> seeds = noise_seeds();
  for (const char* name : {"fandisk", "bunny00", "mech-holes-shark"}) {
    const Mesh mesh = io::read_mesh(test::data_file(std::string("meshes/") + name + ".off"));
    const double side = std::string(name) == "fandisk" ? 1.0 : BoundingBox::of(mesh.vertices).largest_side();
    for (double level : {0.005, 0.01, 0.02})
      for (const std::uint64_t seed : seeds) {
        const double sigma = level * side;
        const Points noisy = add_gaussian_noise(mesh.vertices, sigma, seed);
        const KdTree tree(noisy);
        const double estimate = estimate_noise_sigma(noisy, tree, 2);
        INFO(name << " sigma " << sigma << " seed " << seed << " estimate " << estimate);
        CHECK(estimate == Approx(sigma).epsilon(0.2));
      }
  }
}

TEST_CASE("the noise estimate stays within 20% where the first rungs' balls lie inside the noise", "[noise][data]") {
  // blade's (8,231) and bunny's (37,706) vertices at 4% of the size, and 10⁵ samples of blade at 1%: σ
  // is several point spacings, and the first rungs' estimates are truncated scales that grow with R too
  // slowly for the 1.3× test to reject them. Without the point-count test they came out at 0.19σ, 0.24σ
  // and 0.15σ. The sanitizer run (PCSD_TEST_QUICK) takes blade's vertices only: the same code, without
  // the ~4 instrumented minutes of the two larger clouds.
  struct Case { const char* name; std::size_t samples; double level; };
  std::vector<Case> cases = {Case{"blade", 0, 0.04}};
  if (!std::getenv("PCSD_TEST_QUICK")) cases.insert(cases.end(), {Case{"bunny00", 0, 0.04}, Case{"blade", 100000, 0.01}});
  for (const Case& c : cases) {
    const Mesh mesh = io::read_mesh(test::data_file(std::string("meshes/") + c.name + ".off"));
    const Points clean = c.samples ? sample_surface(mesh, c.samples, 1) : mesh.vertices;
    const double sigma = c.level * BoundingBox::of(clean).largest_side();
    const Points noisy = add_gaussian_noise(clean, sigma, 1);
    const KdTree tree(noisy);
    const double estimate = estimate_noise_sigma(noisy, tree, 2);
    INFO(c.name << " samples " << c.samples << " sigma " << sigma << " estimate " << estimate);
    CHECK(estimate == Approx(sigma).epsilon(0.2));
  }
}

TEST_CASE("the noise estimate stays within 20% where the shape departs from a quadric faster than the noise", "[noise][data]") {
  // cheese's (8,629) and femur's (3,897) vertices at 2% of the size: the ball of the first wide rung spans
  // the noise (its point count grows like an area), but the next rung's fit adds the shape's misfit and
  // reads more than 1.3× as much. The ladder used to climb on and came out at 15σ and 3.0σ.
  for (const char* name : {"cheese", "femur"}) check_vertices(name, 0.02);
}

TEST_CASE("the noise estimate stays within 20% on a thin tube whose radius is a few σ", "[noise][data]") {
  // knot1's (3,200) vertices at 2% of the size: a tube of radius ≈ 4σ bends into the ball, so the
  // point count of the first wide rung grows faster than an area (×2.36 per rung) while its scale stays
  // put (×1.13). Taken for a ball inside the noise, the ladder climbed into the tube's cross-section on
  // seed 1 (3.95σ; seeds 2 and 3 read 0.96σ and 0.99σ, on the edge of the same test).
  check_vertices("knot1", 0.02);
}

TEST_CASE("a nearly clean estimate is bounded by the scale of the cloud's quietest parts", "[noise]") {
  // A grid (spacing h) that is flat on 40% of its extent and carries bumps of height h and wavelength 4h
  // on the rest, with noise of 0.03h: the bumps' misfit to a quadric dominates the median residual, and
  // the flat part reads the noise. Without the bound (noise.bound: none) the estimate reads 2.1σ, with it
  // 1.3σ (each of seeds 1–3): the bound is 1.5× the quiet parts' lowest decile, about 0.9σ here.
  const int side = 100;
  const double h = 1.0 / side, sigma = 0.03 * h;
  Points clean;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const double x = i * h, y = j * h;
      const double bump = x < 0.4 ? 0.0 : h * std::sin(2 * M_PI * x / (4 * h) + 0.7) * std::sin(2 * M_PI * y / (4 * h) + 0.3);
      clean.push_back(Vec3(x, y, bump));
    }
  for (const std::uint64_t seed : noise_seeds()) {
    const Points noisy = test::noisy(clean, sigma, seed);
    const KdTree tree(noisy);
    const double estimate = estimate_noise_sigma(noisy, tree, 2);
    const double whole = estimate_noise_sigma(noisy, tree, 2, kNoiseSamples, 0.0, false);
    INFO("seed " << seed << " sigma " << sigma << " estimate " << estimate << " without the bound " << whole);
    CHECK(estimate > 0.8 * sigma);
    CHECK(estimate < 1.5 * sigma);
    CHECK(whole > 1.8 * sigma);
  }
}
