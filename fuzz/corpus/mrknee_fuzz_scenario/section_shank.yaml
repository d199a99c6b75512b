shank:
  mass_kg: 2.36
  length_mm: 430
  com_mm: 165
  inertia_kgm2: 0.078
