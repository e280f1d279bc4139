# gts tune tune_paper (status ok), scenario gap_right
# Recheck: gts simulate scenarios/gap_right.yaml reproduces report.json's
# tuned.scenarios[] metrics of this scenario (true plant: plant, law's model: law_plant).
name: tune_paper_gap_right
description: "scenario gap_right of tune_paper: tuned design, law on the nominal plant"
plant:       # the simulated (true) plant
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2
  k_r: 0.3
  alpha_l: 0.002
  alpha_r: 0.001
law_plant:   # the plant the control law is computed with
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2
  k_r: 0.3
  alpha_l: 0.002
  alpha_r: 0.001
plant_model: {deadzone: hard}
initial_state: {theta_l: 2, omega_l: 0, theta_m: 10.001, omega_m: 0}
reference: {type: step, value: 2, initial: 2, time: 0}
controller:
  type: fl
  rho: 25.178203378622815
  # poles: -2.6016375412232526+1.618774549794184i -2.6016375412232526-1.618774549794184i -2.1611764790672163 -4.248677320579853 (the gains below are the exact ones)
  k: [86.2106576223271, 107.95899806192497, 51.92332298917568, 11.613128882093575]
  k_g: 86.2106576223271
  kp: 0.5
  kd: 0.05
  ko: 1
  ks: 0.6
  sample_time: 0
  iota_min: 1e-12
simulation: {t_final: 100, method: auto, rtol: 1e-08, atol: 1e-10, h_init: 0, h_min: 1e-14, max_steps: 5000, output_dt: 0.001, event_tol: 1e-13, event_probes: 4, rk4_dt: 1e-04}
metrics: {settling_band: 0.02, tail_fraction: 0.3, limit_cycle_tol: 1e-06, impact_speed_tol: 1e-08, rest_tol: 1e-06, windows: [[4, 100]], error_times: [10]}
