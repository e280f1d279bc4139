# gts tune tune_robust: status ok, objective 0.000774499713786625 (baseline 1.3846112017379397e-05)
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
  rho: 4.232109086806967
  poles: [{re: -1.8886635932666078, im: 4.724665251426225}, -1.5655447228766282, -3.824047675217982]
  k: [154.99319808715856, 162.14770792953752, 52.23448345418684, 9.166919584627825]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 154.99319808715856   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02}
