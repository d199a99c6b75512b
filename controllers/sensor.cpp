#include "controllers/sensor.h"

#include <cmath>

#include "base/random.h"

namespace mrknee::controllers {

namespace {
// Counter-based draws: a noise sample needs no generator state in the Simbody
// State beyond the sample counter.
double unitOpen(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

double lowPassGain(const SensorParams& p, double dt) { return 1.0 - std::exp(-2.0 * M_PI * p.velocity_cutoff_hz * dt); }

enum Stream : std::uint64_t { kKnee = 1, kThighAngle = 2, kThighRate = 3 };
}  // namespace

double gaussianNoise(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter) {
  const std::uint64_t base = splitmix64(splitmix64(seed) ^ (stream * 0xd1b54a32d192ed03ULL)) ^ counter;
  // Box-Muller on two uniform draws in (0, 1).
  const double u1 = unitOpen(splitmix64(base * 2 + 0)), u2 = unitOpen(splitmix64(base * 2 + 1));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double quantise(const SensorParams& p, double angle_rad) {
  if (p.adc_bits <= 0) return angle_rad;  // an ideal sensor
  const double lsb = p.range_rad / std::ldexp(1.0, p.adc_bits);
  return std::round(angle_rad / lsb) * lsb;
}

KneeReading senseKnee(const SensorParams& p, SensorMemory& mem, double true_angle_rad, double dt_s) {
  const std::uint64_t k = mem.started ? mem.sample + 1 : 0;
  const double noisy = true_angle_rad + (p.noise_rad > 0 ? p.noise_rad * gaussianNoise(static_cast<std::uint64_t>(p.seed), kKnee, k) : 0.0);
  const double reading = quantise(p, noisy);
  if (!mem.started) {
    mem.ring.fill(reading);  // the sensor has read this angle since before t = 0
    mem.started = true;
    mem.sample = 0;
    mem.prev_angle = reading;
    mem.rate = 0.0;
    return {reading, 0.0};
  }
  mem.sample = k;
  const int n = kMaxSensorDelay + 1;
  mem.ring[k % n] = reading;
  const double angle = mem.ring[(k + n - p.delay_samples) % n];
  const double raw = (angle - mem.prev_angle) / dt_s;
  mem.rate += lowPassGain(p, dt_s) * (raw - mem.rate);  // first-order low pass, exact for a held input
  mem.prev_angle = angle;
  return {angle, mem.rate};
}

ThighReading senseThigh(const SensorParams& p, SensorMemory& mem, double angle, double rate, double acc, double dt_s) {
  if (p.thigh_source != "imu") return {angle, rate, acc};
  const std::uint64_t k = mem.sample;
  const double a = angle + p.imu_angle_noise_rad * gaussianNoise(static_cast<std::uint64_t>(p.seed), kThighAngle, k);
  const double w = rate + p.imu_rate_noise_rad_s * gaussianNoise(static_cast<std::uint64_t>(p.seed), kThighRate, k);
  if (k == 0) {
    mem.prev_thigh_rate = w;
    mem.thigh_acc = 0.0;
  } else {
    mem.thigh_acc += lowPassGain(p, dt_s) * ((w - mem.prev_thigh_rate) / dt_s - mem.thigh_acc);
    mem.prev_thigh_rate = w;
  }
  return {a, w, mem.thigh_acc};
}

}  // namespace mrknee::controllers
