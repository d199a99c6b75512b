# The seed's hinge linkage alone (Zuo et al. 2021, section 2.1 and Fig. 4):
# |CB| = 45 mm, |CD| = 240 mm, psi0 = 0 (MODEL.md, "Hinge linkage").
#   mrknee geometry examples/geometry/seed.yaml --out runs/geometry-seed
# base: my_scenario.yaml   # optional: the gait and the damper come from it (default: the built-in scenario)
variants:
  - {name: seed, linkage.l_cb_mm: 45, linkage.l_cd_mm: 240, linkage.psi0_deg: 0}
