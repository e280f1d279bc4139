# Deterministic error of the stiff-gear fit (../../README.md, the stiff gear): the fit of
# ../problem_events_factor2.yaml started at the truth on a log of sim_quantised_noise_free.yaml (angle noise
# 1e-8 rad, torque noise 1e-6 relative, acceptance encoders, grid through 0; input_hold: linear).
name: stiff_quantised_noise_free_linear
plant: {J_m: 2.0e-4, J_l: 0.05, c_m: 0.01, c_l: 0.2, N0: 10, k_l: 300, k_r: 400, alpha_l: 0.005, alpha_r: 0.003}
identify:
  synthetic: {problem: sim_quantised_noise_free.yaml}
  model: hard_events
  input_hold: linear
  free:
    k_l: {initial: 300}
    k_r: {initial: 400}
    alpha_l: {initial: 0.005}
    alpha_r: {initial: 0.003}
