# gts identify: the problem as run (after --set), from results/identification/realistic/problem.yaml
name: identify_realistic
description: "k_l, k_r, alpha_l, the Coulomb frictions T_cm, T_cl, the load-encoder offset delta, the torque constant K_t and a torque bias of the realistic experiment (experiment.yaml: Coulomb 7.5 % of the peak torques, delta 0.05 rad, true K_t 0.98, counts, 1 % jitter), from k and alpha_l off by 2x, the frictions by 1.5x / 0.7x, delta = 0, K_t from its nominal 1.0 (the datasheet value, 2 % off), bias 0. alpha_r is held at its value: delta and the gap's centre are one direction (only delta - (alpha_r - alpha_l)/(2 N0) is seen in a log). The fit is compared with the one without Coulomb friction (BIC) and the gap tested (backlash detected). Monte Carlo over sensor seeds 1..30 (noise and jitter redrawn)."
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001, K_t: 1.0}
identify:
  synthetic:
    problem: experiment.yaml
    monte_carlo: 30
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
