foot:
  heel_mm: [-50, -60]
  toe_mm: [160, -60]
  radius_mm: 20
