# ../../../../problems/identify_stiff_gear_pd_fast_sine.yaml with (nearly) noise-free sensors:
# angle noise 1e-8 rad, torque noise 1e-6 relative, no encoder quantisation. See README.md here.
name: stiff_sine_noise_free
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
reference: {type: sine, amplitude: 2.0, frequency: 2.0, offset: 0.0, phase: 0.0}
controller: {type: pd, kp: 1.0, kd: 0.05}
simulation: {t_final: 5, rtol: 1.0e-9, atol: 1.0e-12, output_dt: 0.0005}
sensor:
  rate: 2000
  counts_motor: 0
  counts_load: 0
  noise_theta_m: 1.0e-8
  noise_theta_l: 1.0e-8
  noise_tau_relative: 1.0e-6
  seed: 1
