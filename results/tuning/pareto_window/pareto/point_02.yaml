# Pareto point 2 of tune_paper: torque_peak ≤ 0.14027042263601824, status not_converged (dominated)
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_02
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
  rho: 1.2117808671055592
  poles: [-0.5794294091243741, -7.292152677186257, {re: -1.6261997752417094, im: 3.6199151273867263}]
  k: [66.54114603923169, 137.70644850585003, 45.57512899457623, 11.123981636794051]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 66.54114603923169   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [10], rest_tol: 1e-06}
