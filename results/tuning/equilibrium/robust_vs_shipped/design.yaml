# gts tune tune_robust: status ok, objective 0.00019034885632551735 (baseline 9.716561716111016e-06)
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_robust_design
description: "design tuned by gts tune from tune_robust"
plant:   # nominal plant: the law's model and the simulated plant
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2
  k_r: 0.3
  alpha_l: 0.002
  alpha_r: 0.001
initial_state: {theta_l: 2, omega_l: 0.5, theta_m: 10, omega_m: 1}
reference: {type: step, value: 2}
controller:
  type: fl
  rho: 0.1750868545477218
  poles: [{re: -1.1251023685153763, im: 5.511853422518946}, -0.6732661234449135, -2.2070229071816128]
  k: [47.02379659082169, 94.49434140303237, 39.61353726877854, 5.130493767657279]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 47.02379659082169   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
