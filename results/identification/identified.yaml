# gts identify: identify_paper — status ok
# ok: 4 stages, 10 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 0.2000019245 ± 1.61098e-06  [0.199999, 0.200005]
#   k_r = 0.3000027185 ± 3.85358e-06  [0.299995, 0.30001]
#   alpha_l = 0.00200467409 ± 2.7899e-06  [0.00199921, 0.00201014]
#   alpha_r = 0.001001005703 ± 2.4962e-06  [0.000996113, 0.0010059]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.003006 ± 4.825e-06 rad, 95 % interval [0.002996, 0.003015] excludes 0
name: identify_paper_identified
plant:
  J_m: 0.01
  J_l: 0.5
  c_m: 0.1
  c_l: 0.12
  N0: 5
  k_l: 0.2000019245
  k_r: 0.3000027185
  alpha_l: 0.00200467409
  alpha_r: 0.001001005703
