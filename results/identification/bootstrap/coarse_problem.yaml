# k_l, k_r, alpha_l, alpha_r from guesses off by 20 % on the coarse encoders of
# coarse_experiment.yaml, standard errors by the linearised parametric bootstrap, Monte Carlo
# over sensor seeds 1..30. cluster_segments: 1 — the segments are long here (the encoder noise
# is q/√12), and the sandwich needs 4·(free) clusters. See README.md.
name: bootstrap_coarse
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
identify:
  synthetic: {problem: coarse_experiment.yaml, monte_carlo: 30}
  covariance: bootstrap
  bootstrap: {samples: 200, seed: 1}
  cluster_segments: 1
  free:
    k_l: {initial: 0.24}
    k_r: {initial: 0.24}
    alpha_l: {initial: 0.0016}
    alpha_r: {initial: 0.0012}
