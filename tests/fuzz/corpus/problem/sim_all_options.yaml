plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
simulation: {t_final: 1e6, method: dopri5, rtol: 1e-300, atol: 1e-300, h_init: 0, h_min: 1e-300, h_max: 1e300, max_steps: 9e15, output_dt: 1e-300, event_tol: 1e-13, event_probes: 1000000000}
