bound:
  stance_weight: 1
  current_change_weight: 0.0001
  segment_s: 0.05
  substeps: 2
  starts: 4
  max_iterations: 150
  tolerance: 1e-06
  seed: 1
  periodic: true
  torque_limit_nm: 0
