# gts identify: the problem as run (after --set), from results/identification/speeds/problem.yaml
name: identify_speeds
description: k_l, k_r, alpha_l, alpha_r from the 10 s log of experiment.yaml (speeds logged with 1e-4 rad/s noise), guesses off by a factor of 2, Monte Carlo over sensor seeds 1..30; run with --set identify.use_speeds=true|omega_l|false (README).
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
identify:
  synthetic:
    problem: experiment_exact.yaml
    monte_carlo: 30
  use_speeds: omega_l
  free:
    k_l: {initial: 0.4}
    k_r: {initial: 0.15}
    alpha_l: {initial: 0.001}
    alpha_r: {initial: 0.002}
