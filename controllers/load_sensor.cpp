#include "controllers/load_sensor.h"

#include <algorithm>
#include <cmath>

#include "controllers/sensor.h"

namespace mrknee::controllers {

namespace {
// Noise streams of gaussianNoise: sensor.cpp uses 1 (knee), 2 and 3 (thigh IMU);
// these must differ so that the load noise is independent of the angle noise.
enum Stream : std::uint64_t { kPylonAxial = 4, kPylonMoment = 5 };

// The detector: one event per sample at most, each once per stance, in order.
// Toe-off may come at any point of a stance (a short or toe-only contact skips
// foot flat and heel off); the next stance starts from heel strike again.
GaitEvent detect(const LoadSensorParams& p, LoadSensorMemory& mem, double axial_n, double moment_nm,
                 double body_weight_n) {
  if (!(body_weight_n > 0)) return GaitEvent::None;
  const double load_bw = axial_n / body_weight_n;
  if (mem.phase == StancePhase::Swing) {
    if (load_bw <= p.heel_strike_bw) return GaitEvent::None;
    mem.phase = StancePhase::Loading;
    return GaitEvent::HeelStrike;
  }
  if (load_bw < p.toe_off_bw) {
    mem.phase = StancePhase::Swing;
    return GaitEvent::ToeOff;
  }
  if (load_bw < p.cop_min_load_bw) return GaitEvent::None;  // the CoP is not trusted this light
  const double d = copEstimate(axial_n, moment_nm);
  if (mem.phase == StancePhase::Loading && d >= p.foot_flat_cop_m) {
    mem.phase = StancePhase::FootFlat;
    return GaitEvent::FootFlat;
  }
  if (mem.phase == StancePhase::FootFlat && d >= p.heel_off_cop_m) {
    mem.phase = StancePhase::HeelOff;
    return GaitEvent::HeelOff;
  }
  return GaitEvent::None;
}
}  // namespace

const char* gaitEventName(GaitEvent e) {
  switch (e) {
    case GaitEvent::HeelStrike: return "heel_strike";
    case GaitEvent::FootFlat: return "foot_flat";
    case GaitEvent::HeelOff: return "heel_off";
    case GaitEvent::ToeOff: return "toe_off";
    case GaitEvent::None: break;
  }
  return "";
}

double quantiseBipolar(double value, double full_scale, int adc_bits) {
  if (adc_bits <= 0) return value;  // an ideal sensor
  const double levels = std::ldexp(1.0, adc_bits);
  const double lsb = 2.0 * full_scale / levels;
  // A two's-complement converter: codes -2^(b-1) .. 2^(b-1) - 1, clamped beyond.
  const double code = std::clamp(std::round(value / lsb), -levels / 2, levels / 2 - 1);
  return code * lsb;
}

double copEstimate(double axial_n, double moment_nm) { return axial_n > 0 ? -moment_nm / axial_n : 0.0; }

LoadReading senseLoad(const LoadSensorParams& p, long long seed, LoadSensorMemory& mem, double true_axial_n,
                      double true_moment_nm, double body_weight_n) {
  const std::uint64_t k = mem.started ? mem.sample + 1 : 0;
  const std::uint64_t s = static_cast<std::uint64_t>(seed);
  const double axial_noisy = true_axial_n + (p.axial_noise_n > 0 ? p.axial_noise_n * gaussianNoise(s, kPylonAxial, k) : 0.0);
  const double moment_noisy =
      true_moment_nm + (p.moment_noise_nm > 0 ? p.moment_noise_nm * gaussianNoise(s, kPylonMoment, k) : 0.0);
  const double axial_q = quantiseBipolar(axial_noisy, p.axial_full_scale_n, p.adc_bits);
  const double moment_q = quantiseBipolar(moment_noisy, p.moment_full_scale_nm, p.adc_bits);
  double axial = axial_q, moment = moment_q;
  if (!mem.started) {
    // The sensor has read this load since before t = 0 (as senseKnee).
    mem.axial_ring.fill(axial_q);
    mem.moment_ring.fill(moment_q);
    mem.started = true;
    mem.sample = 0;
    mem.phase = StancePhase::Swing;
  } else {
    mem.sample = k;
    const int n = kMaxLoadSensorDelay + 1;
    const int delay = std::clamp(p.delay_samples, 0, kMaxLoadSensorDelay);
    mem.axial_ring[k % n] = axial_q;
    mem.moment_ring[k % n] = moment_q;
    axial = mem.axial_ring[(k + n - delay) % n];
    moment = mem.moment_ring[(k + n - delay) % n];
  }
  const GaitEvent e = detect(p, mem, axial, moment, body_weight_n);
  return {axial, moment, e, mem.phase != StancePhase::Swing};
}

}  // namespace mrknee::controllers
