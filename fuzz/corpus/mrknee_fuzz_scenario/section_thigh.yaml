thigh:
  mass_kg: 1.02
  length_mm: 460
  com_mm: 360
  inertia_kgm2: 0.356
