# gts identify: identify_stiff_events_factor2 — status ok
# ok: 4 stages, 205 iterations
# free parameters (value ± std, 95 % interval, model covariance):
#   k_l = 300.1322302 ± 0.128294  [299.881, 300.384]
#   k_r = 400.1991029 ± 0.163895  [399.878, 400.52]
#   alpha_l = 0.0050027772 ± 1.99055e-06  [0.00499888, 0.00500668]
#   alpha_r = 0.002998427668 ± 1.92276e-06  [0.00299466, 0.0030022]
name: identify_stiff_events_factor2_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.1322302
  k_r: 400.1991029
  alpha_l: 0.0050027772
  alpha_r: 0.002998427668
