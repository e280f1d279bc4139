# A stiff, realistic gear for identification (issue 5, results/identification/stiff/):
# J_m = 2e-4 kg·m², J_l = 0.05 kg·m², N0 = 10, k_l = 300, k_r = 400 N·m/rad, gap
# −0.005 … 0.003 rad; the drive-train mode at ω ≈ 1500–1700 rad/s (≈ 250 Hz). The friction
# coefficients give that mode a damping ratio of about 0.02 (lighter damping makes the
# load-side PD below unstable). PD (25) on the load with kp 1, kd 0.05 tracking a sine; the
# gear chatters through the gap (about 50 contact changes per second). Logged at 2 kHz by
# the acceptance sensors (2^16 / 2^18 counts/rev, 1e-5 rad noise, 1 % torque noise).
name: identify_stiff_gear_pd_sine
plant:
  J_m: 2.0e-4
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300
  k_r: 400
  alpha_l: 0.005
  alpha_r: 0.003
initial_state: {theta_l: 0.0, omega_l: 0.0, theta_m: 0.0, omega_m: 0.0}
reference: {type: sine, amplitude: 0.5, frequency: 0.5, offset: 0.0, phase: 0.0}
controller: {type: pd, kp: 1.0, kd: 0.05}
simulation: {t_final: 5, rtol: 1.0e-9, atol: 1.0e-12, output_dt: 0.0005}
sensor:
  rate: 2000
  counts_motor: 65536
  counts_load: 262144
  noise_theta_m: 1.0e-5
  noise_theta_l: 1.0e-5
  noise_tau_relative: 0.01
  seed: 1
