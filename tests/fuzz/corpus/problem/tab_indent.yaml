plant:
	J_m: 1
