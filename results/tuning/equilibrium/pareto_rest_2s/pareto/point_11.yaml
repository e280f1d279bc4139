# Pareto point 11 of tune_paper: torque_peak ≤ 0.08633285915364088 N·m, status ok
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_11
description: "design tuned by gts tune from tune_paper"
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
  rho: 0.10162651692517574
  poles: [{re: -0.6143786081446135, im: 5.981570327829237}, {re: -0.6813640374928202, im: 0.8334619553389884}]
  k: [41.90250614288601, 50.695700907629664, 38.99002239947741, 2.5914852912748674]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 41.90250614288601   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02}
