# gts identify: the problem as run (after --set), from results/identification/bootstrap/realistic_problem.yaml
name: bootstrap_realistic
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
identify:
  synthetic:
    problem: ../realistic/experiment.yaml
    monte_carlo: 30
  covariance: bootstrap
  bootstrap: {samples: 200, seed: 1}
  free:
    k_l: {initial: 0.4}
    k_r: {initial: 0.15}
    alpha_l: {initial: 0.001}
    T_cm: {initial: 0.03}
    T_cl: {initial: 0.021}
    delta: {initial: 0.0}
    K_t: {initial: 1.0}
    tau_bias: {initial: 0.0}
