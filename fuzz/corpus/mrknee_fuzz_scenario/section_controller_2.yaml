controller:
  plugin:
    path: ""
    params: ""
  sosmc:
    lambda_per_s: 20
    eps_rad_s2: 2
    mu1_nm_per_s: 0.5
    mu2_nm: 0.2
  smc:
    lambda_per_s: 20
    k_nm: 3
    boundary_rad_s: 0.5
