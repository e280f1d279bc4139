# Pareto point 0 of tune_paper_equilibrium: rest_time_constant ≤ 0.12111816591520858, status not_converged
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_equilibrium_point_00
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
  rho: 0.20898699268750326
  poles: [-1.3605870492040033, -10.464582461522946, -1.3602584486853395, -10.449427896325808]
  k: [202.37747963896683, 336.22806725665987, 168.10344085065512, 23.634855855738095]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 202.37747963896683   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
