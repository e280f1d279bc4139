plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
design:
  poles:
    - {type: real, multiplicity: 4, rate: [1, 5]}
  log10_rho: [-1, 4]
objective: {steady_state_error_worst: 1}
constraints:
  torque_peak: {max: 0.15}
  settling_time: [{max: 4}, {max: 5, starts: [a]}]
  window_error: {vs_baseline: 0.5, at_least: 1e-6, starts: [a, b]}
  rest_decay_rate: {min: 0.01}
  contact_decay_rate: {min: 0.01}
  impacts: {max: 3}
contact_stiffness: [0.01, 1]
window: [5, 10]
error_time: 9
rest_tol: 1e-6
