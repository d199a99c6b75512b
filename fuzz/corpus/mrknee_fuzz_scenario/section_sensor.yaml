sensor:
  adc_bits: 12
  range_deg: 360
  noise_deg: 0
  delay_samples: 0
  seed: 1
  thigh_source: reference
  imu_angle_noise_deg: 0
  imu_rate_noise_deg_s: 0
  velocity_cutoff_hz: 50
