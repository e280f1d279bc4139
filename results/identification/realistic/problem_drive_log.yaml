name: identify_realistic_drive_log
description: >-
  The fit of problem.yaml on the drive export that `gts simulate experiment.yaml --log
  realistic.csv` writes (time in ms, the current iq_A in A, encoders in counts), read back
  through identify.columns (the mapping printed in the log's metadata; tau's scale: K_t, the
  plant's torque constant, nominal 1.0 and free). The bench of issue 16 (a 20 s log).
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001, K_t: 1.0}
identify:
  logs: [realistic.csv]
  columns:
    t: {column: time_ms, unit: ms}
    tau: {column: iq_A, unit: A, scale: K_t}
    theta_m: {column: motor_counts, unit: counts, counts_per_rev: 65536}
    theta_l: {column: load_counts, unit: counts, counts_per_rev: 262144}
  compare_coulomb: true
  covariance: max
  free:
    k_l: {initial: 0.4}
    k_r: {initial: 0.15}
    alpha_l: {initial: 0.001}
    T_cm: {initial: 0.03}
    T_cl: {initial: 0.021}
    delta: {initial: 0.0}
    K_t: {initial: plant}
    tau_bias: {initial: 0.0}
