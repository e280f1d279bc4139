# gts identify: identify_speeds — status ok
# ok: 4 stages, 12 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000020043 ± 1.95944e-06  [0.199998, 0.200006]
#   k_r = 0.3000017187 ± 5.06765e-06  [0.299992, 0.300012]
#   alpha_l = 0.002003818994 ± 3.14978e-06  [0.00199765, 0.00200999]
#   alpha_r = 0.001000180604 ± 3.19179e-06  [0.000993925, 0.00100644]
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000020043
  k_r: 0.3000017187
  alpha_l: 0.002003818994
  alpha_r: 0.001000180604
