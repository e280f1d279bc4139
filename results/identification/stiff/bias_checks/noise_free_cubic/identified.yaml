# gts identify: stiff_noise_free_cubic — status not_converged
# continuation in rho stopped after 8 stages with smooth-vs-hard mismatch 358.154 standard errors (tolerance 10)
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 299.9988541 ± 0.00483628  [299.989, 300.008]
#   k_r = 400.0054998 ± 0.000305145  [400.005, 400.006]
#   alpha_l = 0.004999868899 ± 1.43361e-07  [0.00499959, 0.00500015]
#   alpha_r = 0.00300003014 ± 8.31185e-09  [0.00300001, 0.00300005]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.008 ± 1.375e-07 rad, 95 % interval [0.008, 0.008] excludes 0
name: stiff_noise_free_cubic_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 299.9988541
  k_r: 400.0054998
  alpha_l: 0.004999868899
  alpha_r: 0.00300003014
