contact:
  stiffness_n_per_m15: 2000000
  dissipation_s_per_m: 1
  friction: 0.8
  friction_model: bristle
  bristle_stiffness_n_per_m: 200000
  bristle_damping_ns_per_m: 1500
  transition_mm_s: 50
