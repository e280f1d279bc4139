base: &b {J_m: 0.01}
plant: {<<: *b, J_l: 0.5}
