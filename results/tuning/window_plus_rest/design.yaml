# gts tune tune_paper: status ok, objective 0.0009768441725024335 (baseline 0.0025263456154354103)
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
  rho: 22.982813516473847
  poles: [{re: -2.7730557143813894, im: 1.101476301250593}, -2.6215229545140004, -3.3161506633235365]
  k: [77.39779468778174, 101.07800240595847, 50.527452633961445, 11.483785046600316]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 77.39779468778174   # = k1, unit DC gain
simulation: {t_final: 100, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02, windows: [[4, 100]], error_times: [100], rest_tol: 1e-06}
