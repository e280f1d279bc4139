# gts tune tune_paper: status not_converged, objective 0.00014854510293682566 (baseline 0.0007676463861376881)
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
  rho: 2.804565225795701
  poles: [{re: -1.9679391751545494, im: 3.011351801210213}, -1.6310398304411013, -4.188038355229271]
  k: [88.39829097916986, 102.1902556486385, 42.67506548628991, 9.75495653597947]   # coefficients of the pole polynomial (reference; agree with poles)
  k_g: 88.39829097916986   # = k1, unit DC gain
simulation: {t_final: 10, rtol: 1e-08, atol: 1e-10, output_dt: 0.001, h_init: 0, h_min: 1e-14, max_steps: 5000000, event_tol: 1e-13, event_probes: 4}
metrics: {settling_band: 0.02}
