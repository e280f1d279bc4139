# gts identify: identify_stiff_events_factor2 — status ok
# ok: 4 stages, 186 iterations (final stage stopped by the settle rule: no free parameter moved more than 1e-06 relative over 10 iterations)
# free parameters (value ± std, 95 % interval, model covariance):
#   k_l = 300.1322442 ± 0.128294  [299.881, 300.384]
#   k_r = 400.1991039 ± 0.163895  [399.878, 400.52]
#   alpha_l = 0.005002776418 ± 1.99054e-06  [0.00499887, 0.00500668]
#   alpha_r = 0.002998427211 ± 1.92276e-06  [0.00299466, 0.0030022]
name: identify_stiff_events_factor2_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.1322442
  k_r: 400.1991039
  alpha_l: 0.005002776418
  alpha_r: 0.002998427211
