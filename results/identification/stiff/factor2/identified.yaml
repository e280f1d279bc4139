# gts identify: identify_stiff_factor2 — status not_converged
# Levenberg–Marquardt stopped in the final stage after 100 iterations without meeting its tolerances (Maximum number of iterations reached. Number of iterations: 100.)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 5238.466644 ± 1095.65  [3091, 7385.94]
#   k_r = 424.8842497 ± 13.0928  [399.222, 450.546]
#   alpha_l = 0.005012102221 ± 1.2612e-05  [0.00498738, 0.00503682]
#   alpha_r = 0.003021401669 ± 9.03663e-06  [0.00300369, 0.00303911]
name: identify_stiff_factor2_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 5238.466644
  k_r: 424.8842497
  alpha_l: 0.005012102221
  alpha_r: 0.003021401669
