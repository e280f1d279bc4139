#!/usr/bin/env python3
"""Writes the pandas-made log fixtures of tests/test_file_formats.cpp (run from this folder;
Debian python3-pandas): a 50-row sensor log as pandas' DataFrame.to_csv writes it by default
(an unnamed index column first) and with quoted names (quoting=csv.QUOTE_NONNUMERIC)."""
import csv

import numpy as np
import pandas as pd

t = np.arange(50) * 1e-3
df = pd.DataFrame({
    "t": t,
    "tau": 0.5 * np.sin(2 * np.pi * 5 * t),
    "theta_m": 0.3 * (1 - np.cos(2 * np.pi * 5 * t)),
    "theta_l": 0.2 * (1 - np.cos(2 * np.pi * 5 * t)),
})
df.to_csv("pandas_log.csv")
df.to_csv("pandas_log_quoted.csv", quoting=csv.QUOTE_NONNUMERIC)
