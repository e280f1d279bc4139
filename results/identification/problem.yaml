# gts identify: the problem as run (after --set), from <built-in identify_paper>
name: identify_paper
description: "k_l, k_r, alpha_l, alpha_r of the paper's plant (Table I) from a 20 s log of PD tracking a sine (embedded:identify_paper_pd_sine: 1 kHz, 2^16 / 2^18 counts/rev encoders, 1e-5 rad noise, 1 % torque noise), initial guesses off by a factor of 2; held-out log: another sine and sensor seed; Monte Carlo over sensor seeds 1..30."
plant: {J_m: 0.01, J_l: 0.5, c_m: 0.1, c_l: 0.12, N0: 5, k_l: 0.2, k_r: 0.3, alpha_l: 0.002, alpha_r: 0.001}
identify:
  synthetic:
    problem: embedded:identify_paper_pd_sine
    validate: [reference.frequency=0.4, reference.amplitude=0.3, sensor.seed=1001]
    monte_carlo: 30
  free:
    k_l: {initial: 0.4}
    k_r: {initial: 0.15}
    alpha_l: {initial: 0.001}
    alpha_r: {initial: 0.002}
