# gts identify: identify_realistic — status ok
# ok: 4 stages, 27 iterations
# free parameters (value ± std, 95 % interval, max covariance):
#   k_l = 0.2000017935 ± 4.48485e-06  [0.199993, 0.200011]
#   k_r = 0.3000006598 ± 8.96524e-06  [0.299983, 0.300018]
#   alpha_l = 0.002004094494 ± 9.82495e-06  [0.00198484, 0.00202335]
#   T_cm = 0.01999365649 ± 8.94549e-06  [0.0199761, 0.0200112]
#   T_cl = 0.02999907412 ± 1.77837e-06  [0.0299956, 0.0300026]
#   delta = 0.05000004589 ± 1.09658e-06  [0.0499979, 0.0500022]
#   K_t = 0.9799279091 ± 8.53086e-05  [0.979761, 0.980095]
#   tau_bias = -1.789532574e-06 ± 7.45227e-06  [-1.6396e-05, 1.28169e-05]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003004 ± 9.825e-06 rad, 95 % interval [0.002985, 0.003023] excludes 0
# Coulomb friction: coulomb by BIC: -851212 (Coulomb, k = 1828) vs -502636 (without, k = 1826), n = 40000; AIC -866927 vs -518334 (agrees)
name: identify_realistic_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000017935
  k_r: 0.3000006598
  alpha_l: 0.002004094494
  alpha_r: 0.001
  T_cm: 0.01999365649
  T_cl: 0.02999907412
  delta: 0.05000004589
  K_t: 0.9799279091
  tau_bias: -1.789532574e-06
