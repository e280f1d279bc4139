plant: !!map {J_m: !!str 0.01}
