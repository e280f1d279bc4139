# Pareto point 9 of tune_paper: torque_peak ≤ 0.18421085000870968, status not_converged
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_09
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
  rho: 0.6372462691882625
  poles: [{re: -1.4387452850303253, im: 0.6701785772915368}, {re: -2.0608863040028336, im: 4.887737156696631}]
  k: [70.88125693822239, 91.34787497526497, 42.51671600310743, 6.999263178066318]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 70.88125693822239   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [10], rest_tol: 1e-06}
