controller:
  type: smc
  rate_hz: 200
