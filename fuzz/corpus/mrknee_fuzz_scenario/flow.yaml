sim: {cycles: 2, eval_cycles: 1}
nominal:
  shank_mass_factor: 1.2
