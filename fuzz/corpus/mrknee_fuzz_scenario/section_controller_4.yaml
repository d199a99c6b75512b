controller:
  impedance_ct:
    kp_per_s2: 400
    kd_per_s: 40
    stance_stiffness_nm_per_rad: 1000
    stance_damping_nms_per_rad: 25
    load_on_bw: 0.1
    load_off_bw: 0.05
    stance_relax_deg_s: 50
