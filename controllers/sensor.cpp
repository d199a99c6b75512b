#include "controllers/sensor.h"

#include <cmath>

namespace mrknee::controllers {

double quantise(const SensorParams& p, double angle_rad) {
  if (p.adc_bits <= 0) return angle_rad;  // an ideal sensor
  const double lsb = p.range_rad / std::ldexp(1.0, p.adc_bits);
  return std::round(angle_rad / lsb) * lsb;
}

KneeReading senseKnee(const SensorParams& p, SensorMemory& mem, double true_angle_rad, double dt_s) {
  const double angle = quantise(p, true_angle_rad);
  if (!mem.started || dt_s <= 0.0) {
    mem = {true, angle, 0.0};
    return {angle, 0.0};
  }
  const double raw = (angle - mem.prev_angle) / dt_s;
  // First-order low pass, discretised exactly for a held input.
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * p.velocity_cutoff_hz * dt_s);
  mem.rate += alpha * (raw - mem.rate);
  mem.prev_angle = angle;
  return {angle, mem.rate};
}

}  // namespace mrknee::controllers
