# gts tune tune_robust: status ok, objective 0.0001905159318988936 (baseline 5.8646932744821356e-05)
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
  rho: 0.24152192363220693
  poles: [{re: -1.1255479796612478, im: 5.51403646238111}, -0.6738043542678122, -2.194495994509961]
  k: [46.831345960206505, 94.17185703669755, 39.60693664476895, 5.119396308100269]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 46.831345960206505   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
