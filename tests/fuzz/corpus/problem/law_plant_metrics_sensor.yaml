plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
law_plant: {k_l: 0.25, alpha_r: 0.002}
initial_state: {theta_l: 0, omega_l: 0, theta_m: 0, omega_m: 0}
metrics: {settling_band: 0.01, tail_fraction: 0.5, limit_cycle_tol: 1e-7, impact_speed_tol: 1e-8, windows: [[1, 2], [5, 10]], error_times: [1, 9], rest_tol: 1e-5}
sensor: {rate: 500, counts_motor: 4096, counts_load: 65536, noise_theta_m: 1e-5, noise_tau: 1e-3, encoder_phase: random, seed: 18446744073709551615}
