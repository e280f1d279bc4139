# gts identify: identify_speeds — status ok
# ok: 4 stages, 12 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000066837 ± 3.41887e-06  [0.2, 0.200013]
#   k_r = 0.3000085493 ± 8.91309e-06  [0.299991, 0.300026]
#   alpha_l = 0.002010043382 ± 5.36988e-06  [0.00199952, 0.00202057]
#   alpha_r = 0.001003783037 ± 5.65904e-06  [0.000992691, 0.00101487]
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000066837
  k_r: 0.3000085493
  alpha_l: 0.002010043382
  alpha_r: 0.001003783037
