# Monte Carlo of the controller's model error: the nominal shank mass off by a
# normally distributed factor (sd 10 %), 20 draws.
#   mrknee sweep examples/sweeps/mass_mc.yaml --out runs/mass_mc
set:
  sim: {cycles: 2, eval_cycles: 1}
random:
  seed: 2021
  count: 20
  keys:
    nominal.shank_mass_factor: {normal: [1.0, 0.1]}
