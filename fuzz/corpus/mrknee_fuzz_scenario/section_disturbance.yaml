disturbance:
  type: none
  amplitude_nm: 0
  start_s: 0
  duration_s: 0.05
  frequency_hz: 1
