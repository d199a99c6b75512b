# The rig gate (issue 21): the walking rig's control experiment. An ideal knee
# that is consistent with the rig (controller.type impedance-ct on the ideal
# torque actuator: a stiff impedance near full extension in stance, computed
# torque tracking in swing) walks every speed of the gait library and every
# ramp. A fall, trip or buckling here is the rig's fault, not a knee's.
# 11 speeds x 9 inclines = 99 runs, 12 strides each (10 evaluated).
#   mrknee sweep examples/sweeps/rig_gate.yaml --jobs 2 --out runs/rig_gate
set:
  mode: walk
  gait.source: library        # kinematics interpolated at gait.speed_mps and the incline
  gait.extrapolate: true      # 0.8 and 1.8 m/s lie just outside the data (0.862 to 1.792 m/s): clamped
  terrain.type: ramp          # incline 0 is level ground
  controller.type: impedance-ct
  controller.actuator: ideal-torque
grid:
  gait.speed_mps: {from: 0.8, to: 1.8, step: 0.1}
  terrain.incline_deg: {from: -10, to: 10, step: 2.5}
