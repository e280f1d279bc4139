# The stiff gear under the flank-loading experiment of
# problems/identify_stiff_gear_pd_fast_sine.yaml (5 s at 2 kHz): the four backlash
# parameters from guesses off by a factor of 2, the final solve on the hard deadzone (2)
# with event-located RK4 (model: hard_events; see ../README.md, the stiff gear).
name: identify_stiff_events_factor2
plant: {J_m: 2.0e-4, J_l: 0.05, c_m: 0.01, c_l: 0.2, N0: 10, k_l: 300, k_r: 400, alpha_l: 0.005, alpha_r: 0.003}
identify:
  synthetic: {problem: ../../../problems/identify_stiff_gear_pd_fast_sine.yaml}
  model: hard_events
  covariance: model   # the robust sandwich under-covers k on this gear (../README.md, the stiff gear)
  free:
    k_l: {initial: 600}
    k_r: {initial: 200}
    alpha_l: {initial: 0.0025}
    alpha_r: {initial: 0.006}
