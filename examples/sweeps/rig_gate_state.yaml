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
  # The gate's energy target, a ledger residual of at most 1e-6 J a stride, needs a
  # tighter accuracy than the walk's 1e-6: there the residual is 1.8 to 2.6e-6 J, at
  # 2e-7 up to 1.0e-6 and at 1e-7 under it (1.1 m/s; test RigGate.TheStatePerson...).
  sim.accuracy: 1e-7
grid:
  gait.speed_mps: {from: 0.8, to: 1.8, step: 0.1}
  terrain.incline_deg: {from: -10, to: 10, step: 2.5}
