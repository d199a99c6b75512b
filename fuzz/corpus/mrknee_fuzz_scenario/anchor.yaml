name: &a x
sensor:
  seed: 7
  adc_bits: 12
