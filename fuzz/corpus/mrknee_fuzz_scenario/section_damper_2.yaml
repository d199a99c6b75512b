damper:
  sigmoid:
    a_s_per_mm: 0.32
    k_per_s: -0.47
    c0_ns_per_mm: 0.33
    b1_n_per_a: 58.69642857142855
    c1_n: 3.881904761904783
    b2_n_per_a: -2.928571428571427
    c2_n: 0.33523809523809334
    current_dependence: linear
    sat_b1_n_per_a: 68.68719589899926
    sat_c1_n: 0.3351255224985795
    i_sat_a: 2.700574687287351
