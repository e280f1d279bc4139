# gts tune tune_robust (status ok), scenario soft_k_x0.8
# Recheck: gts simulate scenarios/soft_k_x0.8.yaml reproduces report.json's
# tuned.scenarios[] metrics of this scenario (true plant: plant, law's model: law_plant).
name: tune_robust_soft_k_x0.8
description: "scenario soft_k_x0.8 of tune_robust: tuned design, law on the nominal plant"
plant:       # the simulated (true) plant
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.16000000000000003
  k_r: 0.24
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
initial_state: {theta_l: 2, omega_l: 0.5, theta_m: 10, omega_m: 1}
reference: {type: step, value: 2, initial: 2, time: 0}
controller:
  type: fl
  rho: 0.24152192363220693
  # poles: -1.1255479796612478+5.51403646238111i -1.1255479796612478-5.51403646238111i -0.6738043542678122 -2.194495994509961 (the gains below are the exact ones)
  k: [46.831345960206505, 94.17185703669755, 39.60693664476895, 5.119396308100269]
  k_g: 46.831345960206505
  kp: 0.5
  kd: 0.05
  ko: 1
  ks: 0.6
  sample_time: 0
  iota_min: 1e-12
simulation: {t_final: 10, method: dopri5, rtol: 1e-08, atol: 1e-10, h_init: 0, h_min: 1e-14, max_steps: 5000000, output_dt: 0.001, event_tol: 1e-13, event_probes: 4, rk4_dt: 1e-04}
metrics: {settling_band: 0.02, tail_fraction: 0.3, limit_cycle_tol: 1e-06, impact_speed_tol: 1e-08, rest_tol: 1e-06, windows: [[4, 10]], error_times: [10]}
