# gts identify: identify_speeds — status ok
# ok: 4 stages, 11 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000017218 ± 2.12848e-06  [0.199998, 0.200006]
#   k_r = 0.300001508 ± 4.96471e-06  [0.299992, 0.300011]
#   alpha_l = 0.00200316519 ± 3.15859e-06  [0.00199697, 0.00200936]
#   alpha_r = 0.0009998381068 ± 3.06893e-06  [0.000993823, 0.00100585]
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000017218
  k_r: 0.300001508
  alpha_l: 0.00200316519
  alpha_r: 0.0009998381068
