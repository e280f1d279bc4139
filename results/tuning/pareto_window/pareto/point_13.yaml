# Pareto point 13 of tune_paper: torque_peak ≤ 0.21525005160962782, status not_converged
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_13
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
  rho: 26.08871080807578
  poles: [{re: -2.432498496935733, im: 1.5882114742608335}, -1.929373895569728, -4.545890844270939]
  k: [74.02020756258655, 97.31730935375688, 48.7123312454609, 11.340261733712133]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 74.02020756258655   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [10], rest_tol: 1e-06}
