# gts identify: identify_speeds — status ok
# ok: 2 stages, 6 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000001907 ± 5.24109e-07  [0.199999, 0.200001]
#   k_r = 0.3000029299 ± 1.43138e-06  [0.3, 0.300006]
#   alpha_l = 0.00200078557 ± 9.53868e-07  [0.00199892, 0.00200266]
#   alpha_r = 0.001000743378 ± 9.18961e-07  [0.000998942, 0.00100254]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003002 ± 9.893e-07 rad, 95 % interval [0.003, 0.003003] excludes 0
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000001907
  k_r: 0.3000029299
  alpha_l: 0.00200078557
  alpha_r: 0.001000743378
