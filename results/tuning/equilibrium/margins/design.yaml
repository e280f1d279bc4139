# gts tune tune_paper_margins: status ok, objective 2.774908900882167e-05 (baseline 0.0007676463861376881)
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_margins_design
description: "design tuned by gts tune from tune_paper_margins"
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
  poles: [{re: -0.9010564938925839, im: 4.414257278916115}, -0.28138946122776964, -9.47682089645217]
  k: [54.12707410130213, 202.873613279093, 40.549645278969415, 11.560323345465108]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 54.12707410130213   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
