#!/usr/bin/env python3
"""Step 1 of the tutorial (README, "Tutorial: the backlash of your own drive"): a drive's
trace export → the log gts identify reads (t [s], tau [N·m], theta_m [rad], theta_l [rad]).

Edit the four lines marked EDIT for your drive: its column names, the torque constant and
the encoder resolutions. Everything else is checks.

    convert_log.py drive.csv log.csv
"""
import sys

import numpy as np
import pandas as pd

K_T = 0.08                                 # EDIT: torque constant [N·m/A] (motor datasheet)
COUNTS_MOTOR, COUNTS_LOAD = 65536, 262144  # EDIT: encoder counts per revolution
COLUMNS = {"t": "Time [ms]", "i": "Iq [A]",  # EDIT: your drive's column names
           "motor": "Motor encoder [cnt]", "load": "Load encoder [cnt]"}
T_SCALE = 1e-3                             # EDIT: the time column in seconds (ms → s)

raw = pd.read_csv(sys.argv[1])
missing = [c for c in COLUMNS.values() if c not in raw.columns]
if missing:
    sys.exit(f"{sys.argv[1]}: no column {missing} (has {list(raw.columns)}); edit COLUMNS")
log = pd.DataFrame({
    "t": raw[COLUMNS["t"]] * T_SCALE,
    # The torque on the motor shaft: tau = K_t · i. A load-side torque would be divided by N0.
    "tau": K_T * raw[COLUMNS["i"]],
    # Angles in rad, motor and load side; both must count positive in the same direction of
    # motion (flip a sign here if one encoder counts the other way).
    "theta_m": raw[COLUMNS["motor"]] * 2 * np.pi / COUNTS_MOTOR,
    "theta_l": raw[COLUMNS["load"]] * 2 * np.pi / COUNTS_LOAD,
})
# gts wants strictly increasing time: drop repeated samples (a drive's buffer wrap, say).
log = log.drop_duplicates(subset="t", keep="first")
if not log["t"].is_monotonic_increasing:
    sys.exit(f"{sys.argv[1]}: time goes backwards at row {int(np.argmax(np.diff(log['t']) < 0)) + 1}")
# No offset is removed: gts' gap is [-alpha_l, alpha_r] around theta = theta_m - N0 theta_l = 0,
# so both encoders must read zero at one instant with the teeth inside the gap (homed
# together at power-up, at rest, say). alpha_l and alpha_r are then the distances from that
# point to the two flanks; their sum, the gap's width, does not depend on where in the gap
# the zero is. (An encoder offset as a fitted parameter is planned.)
with open(sys.argv[2], "w") as f:
    f.write("# units: s,N*m,rad,rad\n")  # optional; gts checks it when present
    log.to_csv(f, index=False, float_format="%.10g")
print(f"{sys.argv[2]}: {len(log)} samples over {log['t'].iloc[-1] - log['t'].iloc[0]:.3f} s, "
      f"|tau| <= {log['tau'].abs().max():.3g} N·m")
