# gts tune tune_paper: status ok, objective 0.0009763524972847826 (baseline 0.002526345613720782)
# Simulate it: gts simulate design.yaml (the controller block can be copied into any
# gts simulate problem).
name: tune_paper_design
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
  rho: 22.968448524064645
  poles: [{re: -2.7729864775872555, im: 1.1026544097936661}, -2.6200265229160107, -3.3180167738308506]
  k: [77.41637935063193, 101.09282348904594, 50.53082023364962, 11.484016251921371]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 77.41637935063193   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [100], rest_tol: 1e-06}
