damper:
  bouc_wen:
    alpha_a_n_per_mm: 1.7570000000000001
    alpha_b_n_per_mm_a: 9.812531250000001
    c0_a_ns_per_mm: 0.26355
    c0_b_ns_per_mm_a: 0.049415625000000005
    c1_a_ns_per_mm: 3.55165
    c1_b_ns_per_mm_a: 0.0416503125
    k0_n_per_mm: 0.588595
    k1_n_per_mm: 0.06275
    x0_mm: 143
    gamma_per_mm_n: 3.63
    beta_per_mm_n: 3.63
    a: 301
    n: 2
