# Experiment for identification (issue 5, results/identification/): the paper's plant
# (Table I) under PD (25) with kp 0.5, kd 0.05 (continuous law) from rest, tracking a sine
# that drives the gear through the gap onto both flanks (θ reaches about ±0.9 rad while the
# gap is −α_l = −0.002 … α_r = 0.001 rad). The sensor block is the acceptance logger:
# 1 kHz, 2^16 counts/rev motor encoder, 2^18 load encoder, 1e-5 rad noise on both, 1 %
# (multiplicative) torque noise. `gts simulate identify_paper_pd_sine.yaml --log a.csv`.
name: identify_paper_pd_sine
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
simulation: {t_final: 20, rtol: 1.0e-10, atol: 1.0e-12, output_dt: 0.001}
sensor:
  rate: 1000
  counts_motor: 65536
  counts_load: 262144
  noise_theta_m: 1.0e-5
  noise_theta_l: 1.0e-5
  noise_tau_relative: 0.01
  seed: 1
