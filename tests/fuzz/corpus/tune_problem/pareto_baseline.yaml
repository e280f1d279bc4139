plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
design:
  poles:
    - {type: real, multiplicity: 4, rate: [1, 5]}
  log10_rho: [-1, 4]
objective: {steady_state_error_worst: 1}
pareto: {enabled: true, levels: 15, torque_min: 0.05, torque_max: 0.5, log_spacing: false, metric: rest_time_constant, local_max_evals: 10}
baseline: {rho: 20, poles: [-3, -3, {re: -2, im: 1}]}
law: fl_printed
settling_band: 0.02
tail_window: 3
