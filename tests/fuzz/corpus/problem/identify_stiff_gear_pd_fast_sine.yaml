# The stiff, realistic gear of identify_stiff_gear_pd_sine.yaml under an experiment that
# loads the flanks (issue 5, results/identification/stiff/): the same plant, PD and sensors,
# but the load-side PD tracks a 2 rad, 2 Hz sine it cannot follow, so the drive pushes the
# gear hard into each flank: contact deflections up to 3e-3 rad (θ between −0.0081 and
# +0.0054 rad), above 1e-3 rad for 68 % of the time, against a θ = θ_m − 10 θ_l noise of
# about 1.3e-4 rad (with the 0.5 rad, 0.5 Hz sine the gear rests on the flanks with
# deflections of 1–4e-4 rad, at the noise level). About 350 contact changes in 5 s.
# J_m = 2e-4 kg·m², J_l = 0.05 kg·m², N0 = 10, k_l = 300, k_r = 400 N·m/rad, gap
# −0.005 … 0.003 rad; drive-train mode ≈ 1 700 rad/s. Logged at 2 kHz by the acceptance
# sensors (2^16 / 2^18 counts/rev, 1e-5 rad noise, 1 % torque noise), each encoder's count
# grid at a random sub-count offset drawn from the seed.
name: identify_stiff_gear_pd_fast_sine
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
  counts_motor: 65536
  counts_load: 262144
  noise_theta_m: 1.0e-5
  noise_theta_l: 1.0e-5
  noise_tau_relative: 0.01
  encoder_phase: random   # each seed its own encoder grid offset (see results/identification/README.md)
  seed: 1
