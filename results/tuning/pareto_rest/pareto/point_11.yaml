# Pareto point 11 of tune_paper_equilibrium: rest_time_constant ≤ 40.87869223939025, status ok
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_equilibrium_point_11
description: "design tuned by gts tune from tune_paper_equilibrium"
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
  rho: 0.1
  poles: [{re: -0.8288922632639372, im: 4.735179009305731}, -0.3009431056380727, -8.467290684652623]
  k: [58.88567994394142, 206.84928375715842, 40.19299769177086, 10.42601831681857]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 58.88567994394142   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
