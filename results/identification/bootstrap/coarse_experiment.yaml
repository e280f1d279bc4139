# The coarse-encoder case of tests/test_identify_bootstrap.cpp: the paper plant under the PD
# sine of ../../../problems/identify_paper_pd_sine.yaml, 8 s, logged by encoders of 2^13 / 2^15
# counts/rev (q = 7.7e-4 / 1.9e-4 rad) with 1e-5 rad of noise (0.013 / 0.05 count of dither)
# and 1 % torque noise, each seed its own encoder grid offset (encoder_phase: random).
name: bootstrap_coarse_experiment
plant:            # Table I (SI units): the truth of the identification study
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2
  k_r: 0.3
  alpha_l: 0.002
  alpha_r: 0.001
initial_state: {theta_l: 0.0, omega_l: 0.0, theta_m: 0.0, omega_m: 0.0}
reference: {type: sine, amplitude: 0.5, frequency: 0.25, offset: 0.0, phase: 0.0}
controller: {type: pd, kp: 0.5, kd: 0.05}
simulation: {t_final: 8, rtol: 1.0e-10, atol: 1.0e-12, output_dt: 0.001}
sensor:
  rate: 1000
  counts_motor: 8192
  counts_load: 32768
  noise_theta_m: 1.0e-5
  noise_theta_l: 1.0e-5
  noise_tau_relative: 0.01
  encoder_phase: random
  seed: 1
