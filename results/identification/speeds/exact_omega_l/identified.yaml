# gts identify: identify_speeds — status ok
# ok: 6 stages, 38 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.200000584 ± 1.09503e-06  [0.199998, 0.200003]
#   k_r = 0.3000065595 ± 2.42013e-06  [0.300002, 0.300011]
#   alpha_l = 0.002001601757 ± 2.0026e-06  [0.00199768, 0.00200553]
#   alpha_r = 0.001003005365 ± 1.6093e-06  [0.000999851, 0.00100616]
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.200000584
  k_r: 0.3000065595
  alpha_l: 0.002001601757
  alpha_r: 0.001003005365
