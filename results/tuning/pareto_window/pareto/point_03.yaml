# Pareto point 3 of tune_paper: torque_peak ≤ 0.14583881268756532, status not_converged
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_03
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
  rho: 1.3361277277878196
  poles: [-0.7017751975175166, -5.372053357916814, {re: -1.7435204258784478, im: 3.7602574664988264}]
  k: [64.76588683902182, 117.49078107393599, 42.12906179550933, 9.560869407191227]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 64.76588683902182   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [10], rest_tol: 1e-06}
