#include "pcsd/shrinkage/hard_threshold.hpp"
#include "pcsd/shrinkage/wiener.hpp"

#include <catch2/catch.hpp>

using namespace pcsd;

TEST_CASE("hard thresholding follows eqs. 4-5", "[shrinkage]") {
  HardThreshold::Params p;
  p.lambda = 2.0;
  p.keep_first = false;
  Eigen::VectorXd c(6);
  c << 5.0, -0.3, 0.2, -2.0, 1.99, 2.01;
  Eigen::VectorXd want(6);
  want << 5.0, 0.0, 0.0, -2.0, 0.0, 2.01;  // τ = λσ = 2.0 · 1.0; kept when |c| ≥ τ
  CHECK(HardThreshold(p).apply(c, nullptr, Eigen::VectorXd::Ones(6)) == want);
  Eigen::VectorXd per(6);  // a noisier coefficient gets a higher threshold
  per << 1, 1, 1, 1, 1, 2;
  CHECK(HardThreshold(p).apply(c, nullptr, per)(5) == 0.0);
  p.keep_first = true;
  c(0) = 0.1;
  CHECK(HardThreshold(p).apply(c, nullptr, Eigen::VectorXd::Ones(6))(0) == 0.1);
  CHECK(HardThreshold(p).apply(Eigen::VectorXd::Zero(4), nullptr, Eigen::VectorXd::Ones(4)) == Eigen::VectorXd::Zero(4));
}

TEST_CASE("Wiener filtering follows eq. 10 (and the BM3D variant)", "[shrinkage]") {
  WienerShrinkage::Params p;
  p.keep_first = false;
  p.noise = "paper";
  Eigen::VectorXd noisy(3), oracle(3);
  noisy << 3.0, 1.0, 0.5;
  oracle << 2.0, 0.0, 0.5;
  const Eigen::VectorXd out = WienerShrinkage(p).apply(noisy, &oracle, Eigen::VectorXd::Ones(3));
  CHECK(out(0) == Approx(4.0 / (4.0 + 1.0) * 3.0));  // c_den² / (c_den² + (c_orig − c_den)²) · c_orig
  CHECK(out(1) == 0.0);
  CHECK(out(2) == Approx(0.5));  // oracle equals the noisy coefficient: kept
  p.noise = "sigma";
  const Eigen::VectorXd bm3d = WienerShrinkage(p).apply(noisy, &oracle, Eigen::VectorXd::Constant(3, 0.5));
  CHECK(bm3d(0) == Approx(4.0 / (4.0 + 0.25) * 3.0));
  CHECK(WienerShrinkage(p).apply(Eigen::VectorXd::Zero(3), &oracle, Eigen::VectorXd::Ones(3)) == Eigen::VectorXd::Zero(3));
  CHECK_THROWS_AS(WienerShrinkage(p).apply(noisy, nullptr, Eigen::VectorXd::Ones(3)), Error);
}
