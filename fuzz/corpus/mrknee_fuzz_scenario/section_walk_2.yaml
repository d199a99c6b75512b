walk:
  thigh_release_start_pct: 50
  thigh_release_end_pct: 65
  thigh_catch_start_pct: 0
  hip_drive: motion
  hip_stiffness_nm_per_rad: 900
  hip_damping_nms_per_rad: 35
  hip_strength_nm: 115
  body_mass_kg: 74.2
  socket_stiffness_n_per_m: 76000
  socket_damping_ns_per_m: 2400
  sound_leg_stiffness_n_per_m: 20000
  sound_leg_damping_ns_per_m: 1700
