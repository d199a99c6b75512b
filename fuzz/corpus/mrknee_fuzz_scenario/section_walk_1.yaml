walk:
  speed_mps: 0
  hip_excursion_mm: 20
  hip_excursion_low_pct: 0
  toe_off_pct: 60
  heel_strike_window_pct: 3
  after_heel_strike_s: 0.03
  start_pct: 30
  buckling_flexion_deg: 25
  buckling_load_bw: 0.5
  fall_drop_mm: 150
  contact_threshold_n: 20
  stance_thigh: leg-line
