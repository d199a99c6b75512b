load_sensor:
  axial_noise_n: 0
  moment_noise_nm: 0
  adc_bits: 12
  axial_full_scale_n: 4000
  moment_full_scale_nm: 200
  delay_samples: 0
  heel_strike_bw: 0.1
  toe_off_bw: 0.05
  foot_flat_cop_mm: 0
  heel_off_cop_mm: 90
  cop_min_load_bw: 0.2
