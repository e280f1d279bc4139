plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
identify:
  logs: [a.csv]
  free: [k_l, k_r]
  model: hard_events
  input_hold: cubic
  use_speeds: omega_l
  segment_time: 0.5
  substeps: 4
  noise: {theta_m: 1e-5, theta_l: 1e-5, omega_m: 1e-3, omega_l: 1e-3, torque: 1e-3, torque_relative: 0.01, reweight: false}
  loss: {type: huber, scale: 3}
  rho: {initial: 10, factor: 10, max_stages: 8, mismatch_tol: 0.1, events_switch: 10}
  solver: {max_iterations: 100, function_tolerance: 1e-10, parameter_tolerance: 1e-10, settle_tolerance: 1e-6, settle_window: 10, threads: 2}
  covariance: model
  cluster_segments: 4
  identifiability: {rcond: 1e-10, max_relative_std: 0.5}
