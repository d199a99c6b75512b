controller:
  pd:
    kp_nm_per_rad: 30
    kd_nms_per_rad: 1
  pd_ct:
    kp_per_s2: 400
    kd_per_s: 40
