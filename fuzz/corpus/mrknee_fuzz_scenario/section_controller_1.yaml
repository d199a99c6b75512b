controller:
  type: sosmc
  inverse: exact
  actuator: mr-damper
  ideal_damper:
    max_damping_nms_per_rad: 50
  bpnn:
    hidden: 0
    seed: 1
  rate_hz: 1000
  lag_compensation: false
  constant:
    current_a: 0
