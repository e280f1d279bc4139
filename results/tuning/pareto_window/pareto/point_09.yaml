# Pareto point 9 of tune_paper: torque_peak ≤ 0.17511019158388474, status not_converged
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
  rho: 1.5138896730494864
  poles: [{re: -1.3382612652342505, im: 0.6441037843040075}, {re: -1.908161845178771, im: 4.986987053519706}]
  k: [62.89019956772655, 84.72875508486446, 40.931410739152994, 6.492846220826043]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 62.89019956772655   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [10], rest_tol: 1e-06}
