name: x
identify: {logs: [a.csv], free: [k_l]}
