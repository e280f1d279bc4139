# gts identify: identify_speeds — status ok
# ok: 4 stages, 10 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000020042 ± 1.95941e-06  [0.199998, 0.200006]
#   k_r = 0.3000017179 ± 5.06759e-06  [0.299992, 0.300012]
#   alpha_l = 0.002003818761 ± 3.14973e-06  [0.00199765, 0.00200999]
#   alpha_r = 0.001000180053 ± 3.19177e-06  [0.000993924, 0.00100644]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003004 ± 5.708e-06 rad, 95 % interval [0.002993, 0.003015] excludes 0
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000020042
  k_r: 0.3000017179
  alpha_l: 0.002003818761
  alpha_r: 0.001000180053
