damper:
  bingham:
    fc_a_n: 3.881904761904783
    fc_b_n_per_a: 58.69642857142855
    c0_a_ns_per_mm: 0.33
    c0_b_ns_per_mm_a: 0
    f0_n: 0.33523809523809334
    v_smooth_mm_s: 6.25
