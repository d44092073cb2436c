#pragma once
/// The noise of a collaborative patch's spectral coefficients.
#include "pcsd/core/types.hpp"
#include "pcsd/laplacian/spectral_basis.hpp"

#include <vector>

namespace pcsd {

/// The noise std of every spectral coefficient of a collaborative patch (row d: coordinate function d in
/// the local frame E, column k: eigenvector k), for i.i.d. noise of std σ on each source coordinate.
/// A point of the collaborative patch is a copy of a source point moved by its member's rotation R_j, so
/// its local noise is Eᵀ R_j ε_s; coefficient k of coordinate d sums Σ_c w_k(c) e_dᵀ Eᵀ R_j(c) ε_s(c) with
/// w_k = A φ_k, and its variance is σ² Σ_s ‖Σ_{c copies s} w_k(c) R_j(c)ᵀ E e_d‖². Without repeated points
/// this is σ for an l2-orthonormal basis; overlapping members repeat points, and thresholding at λσ would
/// let their correlated noise through. Row c of the basis is a copy of `source[c]` in member `member[c]`,
/// whose rotation is `rotation[member[c]]`.
Eigen::Matrix3Xd coefficient_noise(const SpectralBasis& basis, const std::vector<Index>& source,
                                   const std::vector<std::size_t>& member, const std::vector<Mat3>& rotation,
                                   const Mat3& E, double sigma);

/// The noise variance of an estimate Φ (g ⊙ c) of one coordinate function, averaged over the basis's
/// points: Σ_k ‖φ_k‖² g_k² σ_k² / n, from each coefficient's gain g_k (shrunk over noisy) and noise std σ_k
/// (cross-covariances of the coefficients ignored). BM3D weighs each group's estimates by the inverse of
/// this (its N_har for hard thresholding, Σ g_k² for Wiener filtering).
double estimate_noise_variance(const SpectralBasis& basis, const Eigen::VectorXd& gain,
                               const Eigen::VectorXd& coefficient_sigma);

/// tr(H C) for the same estimate f̂ = H f, C the noise covariance of f: Σ_k g_k ‖φ_k‖² σ_k² (exact for an
/// l2-orthonormal basis, where σ_k² = φ_kᵀ C φ_k; an approximation in a mass basis). It is σ² times the
/// estimate's degrees of freedom, the divergence term of Stein's unbiased risk estimate.
double estimate_noise_trace(const SpectralBasis& basis, const Eigen::VectorXd& gain,
                            const Eigen::VectorXd& coefficient_sigma);

/// The α ∈ [0, 1] that minimises Stein's unbiased risk estimate of f + α(f̂ − f), for f̂ = H f linear in
/// the noisy f with noise covariance C: SURE(α) = α²‖f − f̂‖² − tr C + 2[(1 − α) tr C + α tr(HC)] is least at
/// α = (tr C − tr HC) / ‖f − f̂‖². A residual no larger than the noise the estimate removed gives α = 1;
/// a residual that also holds shape the basis could not follow (bias) gives less.
double sure_blend(double residual_sq, double trace_c, double trace_hc);

}  // namespace pcsd
