# Tracking against walking speed and controller rate: 3 x 3 = 9 short runs.
#   mrknee sweep examples/sweeps/speed_rate.yaml --out runs/speed_rate
set:
  sim: {cycles: 2, eval_cycles: 1}
  gait.source: library        # Camargo et al. 2021, interpolated at gait.speed_mps
grid:
  gait.speed_mps: {from: 0.9, to: 1.7, step: 0.4}  # inside the data (0.86 .. 1.79 m/s)
  controller.rate_hz: [250, 500, 1000]
