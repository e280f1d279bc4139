plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
design:
  poles:
    - {type: real, multiplicity: 4, rate: [1, 5]}
  log10_rho: [-1, 4]
objective: {steady_state_error_worst: 1}
solver: {name: ipopt, multistart: 2, max_iter: 10, tol: 1e-7, rk4_dt: 0.001, sample_dt: 0.005, band_margin: 0.001, print_level: 0, mu_strategy: adaptive, mu_init: 1e-4, trust_radius: 0.1, trust_inner_iter: 5, ipopt_global: true, hessian: exact_fd, screen_points: 8}
