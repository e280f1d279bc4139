# gts identify: identify_stiff_events_factor2 — status ok
# ok: 4 stages, 230 iterations
# free parameters (value ± std, 95 % interval, robust covariance):
#   k_l = 300.0689538 ± 0.0771512  [299.918, 300.22]
#   k_r = 400.4683766 ± 0.116212  [400.241, 400.696]
#   alpha_l = 0.005003619409 ± 1.82341e-06  [0.00500005, 0.00500719]
#   alpha_r = 0.002998318917 ± 1.72476e-06  [0.00299494, 0.0030017]
name: identify_stiff_events_factor2_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.0689538
  k_r: 400.4683766
  alpha_l: 0.005003619409
  alpha_r: 0.002998318917
