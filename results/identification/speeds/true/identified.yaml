# gts identify: identify_speeds — status ok
# ok: 4 stages, 10 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000066834 ± 3.41884e-06  [0.2, 0.200013]
#   k_r = 0.3000085483 ± 8.91308e-06  [0.299991, 0.300026]
#   alpha_l = 0.002010042866 ± 5.36983e-06  [0.00199952, 0.00202057]
#   alpha_r = 0.001003782425 ± 5.65902e-06  [0.000992691, 0.00101487]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003014 ± 9.921e-06 rad, 95 % interval [0.002994, 0.003033] excludes 0
name: identify_speeds_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000066834
  k_r: 0.3000085483
  alpha_l: 0.002010042866
  alpha_r: 0.001003782425
