#!/usr/bin/env python3
"""A stand-in for your drive's log, in the units and column names a drive writes.

Reads the log of `gts simulate embedded:identify_paper_pd_sine --log sim.csv` (the paper's
plant under PD, 1 kHz, 2^16 / 2^18 counts/rev encoders, 1 % torque noise; SI units) and writes
it as a servo drive's trace export would: time in milliseconds, the q-axis current in amperes
(tau = K_t i with K_t = 0.08 N·m/A), both encoders in counts, and the drive's own column
names. pandas' default to_csv (an unnamed index column) as many scripts write it.

    stand_in_drive.py sim.csv drive.csv
"""
import sys

import numpy as np
import pandas as pd

K_T = 0.08  # [N·m/A] the motor's torque constant (the stand-in drive's datasheet)
COUNTS_MOTOR, COUNTS_LOAD = 65536, 262144  # counts per revolution of the two encoders

sim = pd.read_csv(sys.argv[1], comment="#")
drive = pd.DataFrame({
    "Time [ms]": sim["t"] * 1e3,
    "Iq [A]": sim["tau"] / K_T,
    "Motor encoder [cnt]": np.rint(sim["theta_m"] * COUNTS_MOTOR / (2 * np.pi)).astype(np.int64),
    "Load encoder [cnt]": np.rint(sim["theta_l"] * COUNTS_LOAD / (2 * np.pi)).astype(np.int64),
})
drive.to_csv(sys.argv[2])
