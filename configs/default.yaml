# What a user should run: the collaborative method with settings chosen on several CGAL models and
# synthetic shapes. Differences from configs/paper.yaml, and why:
#  - seeds by coverage (every point in ≥ 3 patches) instead of a fixed P = 400, which leaves points of
#    unevenly sampled models without estimates;
#  - K = 30 eigenvectors instead of 100: the threshold does the work, and fewer high-frequency vectors
#    keep less noise (fandisk σ = 0.01: 1.83e-5 against 2.05e-5 with K = 100);
#  - groups capped at the 16 best members, candidates from the W = 200 nearest patches, of which only the 32
#    with the closest rotation-invariant shape descriptor are aligned by ICP (2.5-3x faster, and as accurate
#    or better on fandisk, bunny and mech-holes-shark);
#  - ICP also tries PCA-frame initial alignments (the paper aligns means only). They make a run 25–30%
#    longer and hardly matter up to 2% noise (fandisk, 3 seeds at σ = 0.005/0.01/0.02: MSE −0.4/+0.6/−1.8%
#    with means only; five other models at 0.1–2%: −1.3% on average), but where the guide is poor they keep
#    the matching: at 4% of the size, means only lost 24% on blade and 8% on camel (it won 4–8% on four of
#    eight models), and 36% on the thinning test's 10⁴-point sphere at σ ≈ 2 spacings (tests/pipeline);
#  - the MLS pilot is robust (Tukey-reweighted, cut at 3σ): the pcsd output follows its guide's errors,
#    and this guide neither rounds creases nor smooths away a coarse model's shape as much (final MSE,
#    one seed, against the plain pilot: fandisk 0.5/1/2% +0.4/−5/−12%; at 0.25/1/2%: mech-holes-shark
#    −4/−2/+0.4%, cow −30/+1/−3%, elephant −41/−10/−9%; cow and elephant at 0.1%: 5.2× and 3.0× the input
#    MSE instead of 6.2× and 4.4×);
#  - the pilot projects each point by the widest of three radii (1, 1.25, 1.56 × the σ-aware one) whose
#    fits agree within ±1 sd (LPA-ICI; pilot.scales: 3). On flat ground the pcsd output follows its guide's
#    errors, so a guide averaged over more points there pays, and creases stop the ladder: fandisk, 3 seeds
#    at σ = 0.005/0.01/0.02, MSE −13/−10/−2.5%, MedSq −19/−15/−10%; one seed at 1/2% of the size:
#    mech-holes-shark −17/−17%, blade −14/−27%, elephant −0.1/+2.8%, cow +0.5/−0.3%, bull +2.3/−1.5%.
#    Off where σ < 0.2 spacings, where σ̂ is a coarse model's misfit (43 of 50 models at 0.1% unchanged).
#  - phase II's Wiener filter takes σ² as the noise power (BM3D) instead of eq. (10)'s (c_orig − c_den)²:
#    lower final MSE on all ten cells measured (fandisk 0.5/1/2% −3.5/−2/−1%; cow, elephant and
#    mech-holes-shark at 0.25–2%: −0.6 to −6%).
#  - each group's estimate is blended back towards the noisy coordinates by the SURE-optimal α
#    (estimate.blend: sure), and estimates are weighted by BM3D's σ² over their noise variance instead of
#    eq. (7)'s quality (aggregation.quality: variance). Together, against the paper's weights without the
#    blend (fandisk 3 seeds at σ = 0.005/0.01/0.02: −17/−16/−10%; one seed at 0.1/0.5/1/2% of the size:
#    cow −80/−28/−5/−2%, elephant −65/−23/−8/+7%, mech-holes-shark at 0.1/0.5/2% −81/−17/−6%). The blend
#    is what keeps nearly clean coarse models from being smoothed away (cow at 0.1%: 5.4× the input's
#    MSE before, 1.06× now); the variance weight alone was worse on them (cow +84% at 0.1%).
#  - patches in sparse regions are grown to their 16 nearest points (patch.sparse: grow) instead of being
#    skipped, which left their points at the pilot's position (one seed at 0.1/0.5/1/2% of the size:
#    camel −28/−31/−9/−4%, bull −12/−18/−13/−11%, cow −6/−11/−15/−9%, elephant −3/−11/−8/−2%,
#    bunny −23/−12/−9/−16%, mech-holes-shark −6/−17/−10/−3%; fandisk, 3 seeds at σ = 0.005/0.01/0.02:
#    −1/−1/−8%).
#  - where the point spacing is below σ (dense scans), the method runs on a random subset at spacing σ of
#    at least 3·10⁴ points, and the other points are projected onto it (pipeline.thin: 1): r0 and the window,
#    tied to the spacing, shrink against the noise otherwise. Elephant at 10⁵/10⁶ points and 1%: −28/−58%,
#    3.7x/29x faster (with a 10⁴ floor). Against a 10⁴ floor, 3·10⁴ leaves mesh-sized clouds whole, which
#    subsets lost on (1.3–2.6·10⁴ vertices at 1–2%: whole 4–26% better in 10 of 11 cells), and is 2–27%
#    better in 7 of the 8 larger clouds where it binds (5·10⁴ samples of fandisk, elephant, blade; bunny00,
#    refined_elephant; 1–2%), +26% on blade's samples at 1% (its sheets merge in the noise), 1.6–3.9x
#    slower there. Clouds of ≤ 3·10⁴ points are never thinned.
#  - an estimated σ is checked against what the MLS pilot removes with it (noise.check: pilot): where the
#    residual is flatter than a Gaussian (RMS / robust scale < 0.86, a two-mode mixture), the fits span two
#    sheets closer than the fitting ball (blades, a thin tube's two sides), and σ is lowered until it reads
#    0.95. It moves 5 of 300 survey cells (50 models at 0.1–4% of their size), all with σ̂ = 1.6–3.1σ:
#    turbine at 1% 2.76× → 0.60× its input's MSE, knot1 at 4% 1.05× → 0.86×, knot2 at 2% 1.00× → 0.14×.
#  - below 0.2 spacings (nearly clean inputs) the estimate is at most 1.5× the residual scale of the
#    cloud's quietest parts (noise.bound: quiet): i.i.d. noise is the same everywhere, a coarse model's
#    misfit is not. It moves 17 of 49 models at 0.1% of their size: elk and dino (each of 3 noise seeds)
#    and cow (seed 2) come back below their input's MSE instead of above it, hand at 1.34–1.41× instead
#    of 1.74–1.79×, and anchor_dense at 0.45–0.51× instead of 0.31–0.32× (docs/results.md, "A bound from
#    the quietest parts").
method: pcsd
noise:
  sigma: auto            # estimated from the data; give a number when it is known
  check: pilot           # lower an estimate under which the pilot's fits span two sheets (sigma_check.hpp)
  bound: quiet           # below 0.2 spacings, at most 1.5× the residual scale of the cloud's quietest parts
pipeline:
  phases: 2
  thin: 1.0              # a cloud denser than σ runs on a random subset at spacing σ, the rest is projected
  thin_min_points: 30000 # but the subset keeps at least this many points
pilot:
  type: mls              # σ-aware radius (radius_units: auto), robust: 3 (Tukey cut at 3σ)
  scales: 3              # per point the widest of 1, 1.25, 1.56 × that radius its fits agree on (LPA-ICI)
sampling:
  type: fps
  coverage: 3
patch:
  radius: 2.5            # r0 of eq. (8), × the point spacing
  sparse: grow           # where r0 holds fewer than min_points points, the patch is its min_points nearest
  min_points: 16
similarity:
  type: quadratic_distance
  init: pca
  window: 200
  preselect: 32
  mu: 1.0                # × σ
  max_group: 16
laplacian:
  type: knn_graph
  eigenvectors: 30
estimate:
  blend: sure            # f + α(f̂ − f), α from Stein's unbiased risk estimate
aggregation:
  type: paper
  quality: variance      # BM3D's weight: σ² / the noise variance of the group's estimate
phase1:
  shrinkage: {type: hard_threshold, lambda: 2.7}
phase2:
  shrinkage: {type: wiener, noise: sigma}
