# Experiment of the "realistic" identification (issue 16): the paper's plant (Table I) with
# the plant-model extension — Coulomb friction 7.5 % of the peak torques (peak motor torque
# ≈ 0.265 N·m, peak load-side torque N0·D ≈ 0.40 N·m), a load-encoder offset of 0.05 rad and a
# torque column that is a drive quantity u = τ/K_t with the true K_t = 0.98 (the nominal 1 is
# 2 % off) — under PD (25) tracking a sine through both flanks, logged by the acceptance
# sensors (1 kHz, 2^16 / 2^18 counts/rev, 1e-5 rad noise, 1 % torque noise) with 1 %
# timestamp jitter, written as a drive export (time in ms, the current iq_A = u in A, encoders
# in integer counts, speeds in rpm; the identify.columns mapping in its metadata).
# `gts simulate experiment.yaml --log realistic.csv` (issue 16 item 5).
name: realistic_pd_sine
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2
  k_r: 0.3
  alpha_l: 0.002
  alpha_r: 0.001
  T_cm: 0.02       # motor-side Coulomb friction [N·m]
  T_cl: 0.03       # load-side Coulomb friction [N·m]
  delta: 0.05      # load-encoder offset: the log's theta_l is theta_l + 0.05 [rad]
  K_t: 0.98        # the log's tau column is u = tau / 0.98
initial_state: {theta_l: 0.0, omega_l: 0.0, theta_m: 0.0, omega_m: 0.0}
reference: {type: sine, amplitude: 0.5, frequency: 0.25, offset: 0.0, phase: 0.0}
controller: {type: pd, kp: 0.5, kd: 0.05}
# output_dt: jittered samples are interpolated on a grid of ≤ 0.1/rate (io/sensor.hpp).
simulation: {t_final: 20, rtol: 1.0e-10, atol: 1.0e-12, output_dt: 1.0e-4}
sensor:
  rate: 1000
  counts_motor: 65536
  counts_load: 262144
  noise_theta_m: 1.0e-5
  noise_theta_l: 1.0e-5
  noise_tau_relative: 0.01
  jitter: 0.01      # relative std of the sample intervals
  export: drive     # time_ms, iq_A, motor_counts, load_counts, motor_rpm, load_rpm
  seed: 1
