# Whole-cycle walking (stance and swing, 12 strides, metrics over the last 10)
# at 5 speeds across the data (Camargo 2021: 0.86 to 1.79 m/s) by controller:
# 5 x 5 = 25 runs: 16 s of CPU time, about 8 s with --jobs 2 on 2 free cores (measured
# December 2026 on the Release Simbody; 6 of them fall early).
#   mrknee sweep examples/sweeps/walking_speed.yaml --jobs 2 --out runs/walking_speed
set:
  mode: walk
  gait.source: library        # kinematics interpolated at gait.speed_mps; cadence and walking speed follow
grid:
  gait.speed_mps: [0.87, 1.1, 1.33, 1.56, 1.78]
  controller.type: [constant, fsm, sosmc, smc, pd-ct]
