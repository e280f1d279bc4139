# gts identify: identify_speeds — status ok
# ok: 4 stages, 10 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000017218 ± 2.12856e-06  [0.199998, 0.200006]
#   k_r = 0.300001508 ± 4.96481e-06  [0.299992, 0.300011]
#   alpha_l = 0.002003165179 ± 3.15869e-06  [0.00199697, 0.00200936]
#   alpha_r = 0.0009998381182 ± 3.069e-06  [0.000993823, 0.00100585]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003003 ± 5.389e-06 rad, 95 % interval [0.002992, 0.003014] excludes 0
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000017218
  k_r: 0.300001508
  alpha_l: 0.002003165179
  alpha_r: 0.0009998381182
