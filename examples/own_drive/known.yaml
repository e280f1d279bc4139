# Step 2 of the tutorial: what you know of the axis. The drive's datasheet values (SI units)
# and guesses for the gear; gts identify fits the parameters named by --free and keeps the
# others. Guesses a factor 2 off are fine (the fit starts smooth and hardens the deadzone).
plant:
  J_m: 0.01      # motor-side inertia (rotor + pinion) [kg·m²]
  J_l: 0.5       # load inertia [kg·m²]
  c_m: 0.1       # motor-side viscous friction [N·m·s/rad]
  c_l: 0.12      # load viscous friction [N·m·s/rad]
  N0: 5          # gear ratio (theta = theta_m - N0 theta_l)
  k_l: 0.4       # guess: stiffness on the left flank [N·m/rad]
  k_r: 0.15      # guess: stiffness on the right flank [N·m/rad]
  alpha_l: 0.004 # guess: gap to the left flank, motor side [rad]
  alpha_r: 0.0005 # guess: gap to the right flank [rad]
