// The knee angle as the seed's bench measures it: a potentiometer read through
// an ADC (quantised), and a rate from a low-pass-filtered backward difference.
#pragma once

namespace mrknee::controllers {

struct SensorParams {
  int adc_bits = 12;                 // a common microcontroller ADC
  double range_rad = 6.283185307179586;  // full scale of the potentiometer (one turn)
  double velocity_cutoff_hz = 50.0;  // well above the 1 Hz gait, below the 500 Hz Nyquist of 1 kHz
};

struct SensorMemory {
  bool started = false;
  double prev_angle = 0.0, rate = 0.0;
};

struct KneeReading {
  double angle_rad, rate_rad_s;
};

double quantise(const SensorParams& p, double angle_rad);
// One sample: quantises the true angle, differentiates and filters it.
KneeReading senseKnee(const SensorParams& p, SensorMemory& mem, double true_angle_rad, double dt_s);

}  // namespace mrknee::controllers
