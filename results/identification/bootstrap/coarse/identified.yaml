# gts identify: bootstrap_coarse — status ok
# ok: 4 stages, 11 iterations
# free parameters (value ± std, 95 % interval, bootstrap covariance):
#   k_l = 0.2000192823 ± 2.44532e-05  [0.199971, 0.200067]
#   k_r = 0.3000605455 ± 0.000109399  [0.299846, 0.300275]
#   alpha_l = 0.002012703919 ± 4.07344e-05  [0.00193286, 0.00209254]
#   alpha_r = 0.001036320795 ± 7.85808e-05  [0.000882302, 0.00119034]
name: bootstrap_coarse_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000192823
  k_r: 0.3000605455
  alpha_l: 0.002012703919
  alpha_r: 0.001036320795
