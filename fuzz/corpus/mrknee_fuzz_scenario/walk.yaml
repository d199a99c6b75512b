mode: walk
gait:
  source: camargo2021-normal
  speed_mps: 0.8
  incline_deg: 5
