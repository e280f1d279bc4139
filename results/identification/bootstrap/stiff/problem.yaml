# gts identify: the problem as run (after --set), from results/identification/bootstrap/stiff_problem.yaml
name: bootstrap_stiff
plant: {J_m: 2.0e-4, J_l: 0.05, c_m: 0.01, c_l: 0.2, N0: 10, k_l: 300, k_r: 400, alpha_l: 0.005, alpha_r: 0.003}
identify:
  synthetic:
    problem: ../../../problems/identify_stiff_gear_pd_fast_sine.yaml
    monte_carlo: 30
  model: hard_events
  covariance: bootstrap
  bootstrap: {samples: 200, seed: 1}
  free:
    k_l: {initial: 600}
    k_r: {initial: 200}
    alpha_l: {initial: 0.0025}
    alpha_r: {initial: 0.006}
