# The experiment of problems/identify_paper_pd_sine.yaml (paper plant, PD, 0.5 rad 0.25 Hz
# sine, acceptance encoders and 1 % torque noise), 10 s, with exact speeds (no speed noise) on
# omega_m and omega_l. For results/identification/speeds.
name: identify_paper_pd_sine_speeds
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
initial_state: {theta_l: 0.0, omega_l: 0.0, theta_m: 0.0, omega_m: 0.0}
reference: {type: sine, amplitude: 0.5, frequency: 0.25, offset: 0.0, phase: 0.0}
controller: {type: pd, kp: 0.5, kd: 0.05}
simulation: {t_final: 10, rtol: 1.0e-10, atol: 1.0e-12, output_dt: 0.001}
sensor:
  rate: 1000
  counts_motor: 65536
  counts_load: 262144
  noise_theta_m: 1.0e-5
  noise_theta_l: 1.0e-5
  noise_omega_m: 0.0
  noise_omega_l: 0.0
  noise_tau_relative: 0.01
  seed: 1
