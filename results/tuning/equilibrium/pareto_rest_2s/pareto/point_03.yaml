# Pareto point 3 of tune_paper_equilibrium: torque_peak ≤ 0.030712276849886425, status ok
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_equilibrium_point_03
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
  rho: 0.10000000000011328
  poles: [{re: -1.7838311982684067, im: 4.183133173399079}, -1.0663863964735156, -4.112996096233935]
  k: [90.70625216296773, 122.76095322204962, 43.544988132593566, 8.747044889244265]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 90.70625216296773   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
