# gts tune tune_paper (status ok), scenario move
# Recheck: gts simulate scenarios/move.yaml reproduces report.json's
# tuned.scenarios[] metrics of this scenario (true plant: plant, law's model: law_plant).
name: tune_paper_move
description: "scenario move of tune_paper: tuned design, law on the nominal plant"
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
initial_state: {theta_l: 1.5, omega_l: -0.3, theta_m: 7.5, omega_m: -1}
reference: {type: step, value: 2, initial: 2, time: 0}
controller:
  type: fl
  rho: 22.982813516473847
  # poles: -2.7730557143813894+1.101476301250593i -2.7730557143813894-1.101476301250593i -2.6215229545140004 -3.3161506633235365 (the gains below are the exact ones)
  k: [77.39779468778174, 101.07800240595847, 50.527452633961445, 11.483785046600316]
  k_g: 77.39779468778174
  kp: 0.5
  kd: 0.05
  ko: 1
  ks: 0.6
  sample_time: 0
  iota_min: 1e-12
simulation: {t_final: 100, method: auto, rtol: 1e-08, atol: 1e-10, h_init: 0, h_min: 1e-14, max_steps: 5000, output_dt: 0.001, event_tol: 1e-13, event_probes: 4, rk4_dt: 1e-04}
metrics: {settling_band: 0.02, tail_fraction: 0.3, limit_cycle_tol: 1e-06, impact_speed_tol: 1e-08, rest_tol: 1e-06, windows: [[4, 100]], error_times: [100]}
