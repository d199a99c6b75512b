sim:
  cycles: 0
  eval_cycles: 0
  accuracy: 1e-06
  integrator: default
  fixed_step_s: 0.001
  initial_knee_offset_deg: 0
