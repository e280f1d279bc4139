# Pareto point 13 of tune_paper_equilibrium: rest_time_constant ≤ 117.81095267323228, status ok
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_equilibrium_point_13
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
  rho: 0.10000000000000005
  poles: [{re: -0.8248132274453134, im: 4.588585291346812}, -0.2784858087890658, -9.361826612770658]
  k: [56.667223685636046, 213.8371537973904, 40.245482096149146, 11.28993887645035]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 56.667223685636046   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
