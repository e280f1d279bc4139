# Pareto point 12 of tune_paper: torque_peak ≤ 0.09823949290686429 N·m, status ok
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_12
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
  rho: 0.10029111030818058
  poles: [{re: -0.47398791899542086, im: 6.011956080926094}, {re: -0.7065945295824618, im: 0.7824410368199806}]
  k: [40.42297297592716, 52.44892153530153, 38.819439354275, 2.3611648971557653]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 40.42297297592716   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02}
