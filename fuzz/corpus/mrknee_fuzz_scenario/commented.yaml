# mrknee default scenario: the seed's bench test (Zuo et al. 2021). Edit and run with
#   mrknee simulate FILE.yaml
mrknee_version: 0.1.0
name: seed-bench  # a label for the run
mode: bench  # bench: hip fixed in space (the seed's test); walk: whole strides over the terrain, stance under body weight and swing; swing: each stride's swing replayed on a prescribed hip
sim:
  cycles: 0  # gait cycles simulated; 0 = the mode's default (bench 3, walk 12)
  eval_cycles: 0  # last cycles the metrics cover; 0 = the mode's default (bench 1, walk 10)
  accuracy: 1e-06  # integrator relative accuracy
  integrator: default  # Simbody's error-controlled integrators, or a fixed-step scheme with steps on the controller's samples and the coil current in closed form (fixed-euler: semi-explicit Euler; fixed-rk2/3/4); default = the mode's (bench fixed-rk2, with damper.model bouc-wen rk-merson; walk and swing rk-merson)
  fixed_step_s: 0.001  # largest sub-step of the fixed-step schemes (s; each controller period is split into equal sub-steps of at most this)
  initial_knee_offset_deg: 0  # the knee starts this far from its reference (deg)
