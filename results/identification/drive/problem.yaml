name: identify_drive
description: >-
  All eight of J_m, J_l, c_m, c_l, k_l, k_r, alpha_l, alpha_r (N0 known) of the paper's plant
  from the 20 s acceptance log (embedded:identify_paper_pd_sine), initial guesses from the
  equation-error fit (initial: auto) with the fallback values below off by a factor of 2;
  Monte Carlo over sensor seeds 1..30.
plant: {J_m: 0.02, J_l: 0.25, c_m: 0.2, c_l: 0.06, N0: 5, k_l: 0.4, k_r: 0.15, alpha_l: 0.004, alpha_r: 0.0005}
identify:
  synthetic:
    problem: embedded:identify_paper_pd_sine
    monte_carlo: 30
  free: [J_m, J_l, c_m, c_l, k_l, k_r, alpha_l, alpha_r]
