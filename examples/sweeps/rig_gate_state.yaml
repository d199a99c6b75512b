# The rig gate (rig_gate.yaml) with the person whose timing comes from the
# body's state (walk.person: state, biomech/person.h; README "Walking"), still
# experimental: the same 99 conditions and the same ideal knee.
#   mrknee sweep examples/sweeps/rig_gate_state.yaml --jobs 2 --out runs/rig_gate_state
set:
  mode: walk
  gait.source: library
  gait.extrapolate: true      # 0.8 and 1.8 m/s lie just outside the data (0.862 to 1.792 m/s): clamped
  terrain.type: ramp          # incline 0 is level ground
  controller.type: impedance-ct
  controller.actuator: ideal-torque
  walk.person: state
grid:
  gait.speed_mps: {from: 0.8, to: 1.8, step: 0.1}
  terrain.incline_deg: {from: -10, to: 10, step: 2.5}
