# gts identify: identify_stiff_factor2 — status not_converged
# Levenberg–Marquardt stopped in the final stage after 100 iterations without meeting its tolerances (Maximum number of iterations reached. Number of iterations: 100.)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 2280.22311 ± 404.137  [1488.12, 3072.33]
#   k_r = 408.8460464 ± 13.8744  [381.652, 436.04]
#   alpha_l = 0.005002043729 ± 1.28895e-05  [0.00497678, 0.00502731]
#   alpha_r = 0.003016658042 ± 9.69836e-06  [0.00299765, 0.00303567]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.008019 ± 1.613e-05 rad, 95 % interval [0.007987, 0.00805] excludes 0
name: identify_stiff_factor2_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 2280.22311
  k_r: 408.8460464
  alpha_l: 0.005002043729
  alpha_r: 0.003016658042
