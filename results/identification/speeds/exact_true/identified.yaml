# gts identify: identify_speeds — status ok
# ok: 6 stages, 25 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000002189 ± 9.24773e-07  [0.199998, 0.200002]
#   k_r = 0.30000535 ± 2.46389e-06  [0.300001, 0.30001]
#   alpha_l = 0.00200084573 ± 1.73438e-06  [0.00199745, 0.00200425]
#   alpha_r = 0.001002105482 ± 1.57901e-06  [0.000999011, 0.0010052]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003003 ± 2.561e-06 rad, 95 % interval [0.002998, 0.003008] excludes 0
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000002189
  k_r: 0.30000535
  alpha_l: 0.00200084573
  alpha_r: 0.001002105482
