linkage:
  l_cb_mm: 45
  l_cd_mm: 240
  psi0_deg: 0
  b_mm: []
  d_mm: []
