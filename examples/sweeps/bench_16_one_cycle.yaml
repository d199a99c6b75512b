# Sixteen one-cycle bench conditions of equal cost: the sweep scaling benchmark of README (Speed).
set: {sim.cycles: 1, sim.eval_cycles: 1}
grid:
  controller.type: [sosmc, pd]
  nominal.shank_mass_factor: {from: 0.8, to: 1.15, count: 8}
