gait:
  toe_off_pct: 60
