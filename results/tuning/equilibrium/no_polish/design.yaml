# gts tune tune_paper_equilibrium: status ok, objective 6.156964611037097e-06 (baseline 0.0007676463861376881)
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_equilibrium_design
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
  rho: 2.4237839654691498
  poles: [{re: -0.8231940995971813, im: 4.471620486465827}, -0.27351493407843375, -10.020130144653233]
  k: [56.65767066197169, 217.31310140389, 40.36102932088359, 11.940033277926029]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 56.65767066197169   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 10]], error_times: [10], rest_tol: 1e-06}
