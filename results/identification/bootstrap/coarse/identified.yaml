# gts identify: bootstrap_coarse — status ok
# ok: 4 stages, 9 iterations
# free parameters (value ± std, 95 % interval, bootstrap covariance):
#   k_l = 0.2000192811 ± 2.44577e-05  [0.199971, 0.200067]
#   k_r = 0.3000605388 ± 0.000109398  [0.299846, 0.300275]
#   alpha_l = 0.002012701849 ± 4.07459e-05  [0.00193284, 0.00209256]
#   alpha_r = 0.001036316314 ± 7.85801e-05  [0.000882299, 0.00119033]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003049 ± 0.0001169 rad, 95 % interval [0.00282, 0.003278] excludes 0
name: bootstrap_coarse_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000192811
  k_r: 0.3000605388
  alpha_l: 0.002012701849
  alpha_r: 0.001036316314
