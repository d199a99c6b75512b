damper:
  enabled: true
  force_scale: 1
  model: sigmoid
  tau_s: 0.01
  i_max_a: 2
  initial_current_a: 0
  length_min_mm: 190
  length_max_mm: 234.99999999999997
  ref_length_mm: 212.5
  coil_resistance_ohm: 1.25
  stroke_limit: report
