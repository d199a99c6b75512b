nominal:
  shank_mass_factor: 1
  shank_com_factor: 1
  shank_inertia_factor: 1
  thigh_length_factor: 1
  damper_force_factor: 1
  damper_a_factor: 1
  damper_k_factor: 1
  damper_tau_factor: 1
