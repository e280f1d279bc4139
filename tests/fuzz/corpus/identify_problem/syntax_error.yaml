plant: {J_m: [1, 2
