plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
design:
  poles:
    - {type: real, multiplicity: 4, rate: [1, 5]}
  log10_rho: [-1, 4]
objective: {steady_state_error_worst: 1}
solver: {name: nlopt, seed: 7, feasibility_tol: 1e-3, theta_grid: 41, global_algorithm: GN_DIRECT_L, local_algorithm: LD_SLSQP, global_max_evals: 0, local_max_evals: 10, population: 0, xtol_rel: 1e-7, ftol_rel: 1e-9, polish_algorithm: LD_MMA, local_starts: 3, eval_output_dt: 0.01}
