# Whole-cycle walking on ramps from -10 to +10 deg by controller, at Camargo's
# normal speed; the library gait follows the incline (Embry 2018 model):
# 9 x 5 = 45 runs: 34 s of CPU time, about 17 s with --jobs 2 on 2 free cores (measured
# December 2026 on the Release Simbody).
#   mrknee sweep examples/sweeps/terrain_ramps.yaml --jobs 2 --out runs/terrain_ramps
set:
  mode: walk
  gait.source: library
  gait.speed_mps: 1.16
  terrain.type: ramp
grid:
  terrain.incline_deg: {from: -10, to: 10, step: 2.5}
  controller.type: [constant, fsm, sosmc, smc, pd-ct]
