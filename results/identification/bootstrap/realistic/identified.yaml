# gts identify: bootstrap_realistic — status ok
# ok: 4 stages, 27 iterations
# free parameters (value ± std, 95 % interval, bootstrap covariance):
#   k_l = 0.2000017935 ± 1.93389e-06  [0.199998, 0.200006]
#   k_r = 0.3000006598 ± 5.28649e-06  [0.29999, 0.300011]
#   alpha_l = 0.002004094494 ± 5.49762e-06  [0.00199332, 0.00201487]
#   T_cm = 0.01999365649 ± 1.12985e-05  [0.0199715, 0.0200158]
#   T_cl = 0.02999907412 ± 6.77018e-07  [0.0299977, 0.0300004]
#   delta = 0.05000004589 ± 6.54433e-07  [0.0499988, 0.0500013]
#   K_t = 0.9799279091 ± 0.000103736  [0.979725, 0.980131]
#   tau_bias = -1.789532574e-06 ± 1.03969e-05  [-2.21674e-05, 1.85883e-05]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003004 ± 5.498e-06 rad, 95 % interval [0.002993, 0.003015] excludes 0
# Coulomb friction: coulomb by BIC: -851212 (Coulomb, k = 1828) vs -502636 (without, k = 1826), n = 40000; AIC -866927 vs -518334 (agrees)
name: bootstrap_realistic_identified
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
