gait:
  source: camargo2021-normal
  file: ""
  columns:
    percent: gait_percent
    time: time
    thigh: thigh_sagittal_deg
    knee: knee_flexion_deg
  speed_mps: 1.16
  incline_deg: 0
  extrapolate: false
  follow_terrain: true
  cycle_s: 0
