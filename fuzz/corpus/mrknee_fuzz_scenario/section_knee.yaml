knee:
  stops_enabled: true
  extension_stop_deg: 0
  flexion_stop_deg: 140
  stop_stiffness_nm_per_rad: 0
  stop_dissipation_s_per_rad: 2
