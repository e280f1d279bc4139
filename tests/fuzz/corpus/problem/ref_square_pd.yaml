plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
reference: {type: square, amplitude: 1, period: 4, offset: 0.5, time: 1}
controller: {type: pd, kp: 0.5, kd: 0.05, torque_limit: 0.2, sample_time: 0.001}
simulation: {t_final: 5, method: rk4, rk4_dt: 0.0001, output_dt: 0.001}
