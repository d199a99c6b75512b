bound: true
set: {sim.cycles: 1, bound.periodic: false}
grid:
  nominal.shank_mass_factor: {from: 0.8, to: 1.2, count: 3}
  controller.type: [sosmc, pd]
