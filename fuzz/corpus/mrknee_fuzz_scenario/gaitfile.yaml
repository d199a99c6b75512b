gait:
  file: "g.csv"
  columns: {percent: p, thigh: t, knee: k}
