# Pareto point 7 of tune_paper: torque_peak ≤ 0.16289930404109737, status not_converged (dominated)
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_point_07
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
  rho: 0.9941878728515469
  poles: [-1.1481750923445653, -2.021174030261976, {re: -1.979280393932064, im: 4.704949944835467}]
  k: [60.46276272790414, 91.76103470593515, 40.92082769985343, 7.1279099104706685]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 60.46276272790414   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [10], rest_tol: 1e-06}
