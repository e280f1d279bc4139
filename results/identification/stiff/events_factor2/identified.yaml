# gts identify: identify_stiff_events_factor2 — status ok
# ok: 4 stages, 96 iterations (final stage stopped by the settle rule: no free parameter moved more than 1e-06 relative over 10 iterations)
# free parameters (value ± std, 95 % interval, model covariance):
#   k_l = 300.1329343 ± 0.128293  [299.881, 300.384]
#   k_r = 400.199062 ± 0.163895  [399.878, 400.52]
#   alpha_l = 0.005002749518 ± 1.99045e-06  [0.00499885, 0.00500665]
#   alpha_r = 0.002998405293 ± 1.92276e-06  [0.00299464, 0.00300217]
# backlash detected: yes: gap width alpha_l + alpha_r = 0.008001 ± 2.769e-06 rad, 95 % interval [0.007996, 0.008007] excludes 0
name: identify_stiff_events_factor2_identified
plant:
  J_m: 0.0002
  J_l: 0.05
  c_m: 0.01
  c_l: 0.2
  N0: 10
  k_l: 300.1329343
  k_r: 400.199062
  alpha_l: 0.005002749518
  alpha_r: 0.002998405293
