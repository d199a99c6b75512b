// What a real knee senses. The knee angle: a potentiometer read through an ADC
// (Gaussian noise, quantisation, a delay of whole samples), and a rate from a
// low-pass-filtered backward difference. The thigh: the rig's own reference (on
// the bench the thigh follows it exactly) or an IMU (angle and gyro with noise,
// acceleration from the filtered difference of the gyro).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace mrknee::controllers {

struct SensorParams {
  int adc_bits = 12;                 // a common microcontroller ADC
  double range_rad = 6.283185307179586;  // full scale of the potentiometer (one turn)
  double velocity_cutoff_hz = 50.0;  // well above the 1 Hz gait, below the 500 Hz Nyquist of 1 kHz
  double noise_rad = 0.0;            // standard deviation of the angle noise before the ADC
  int delay_samples = 0;             // transport delay, whole samples
  long long seed = 1;                // of every noise draw: runs repeat exactly
  std::string thigh_source = "reference";  // reference | imu
  double imu_angle_noise_rad = 0.0;
  double imu_rate_noise_rad_s = 0.0;
};

constexpr int kMaxSensorDelay = 32;

struct SensorMemory {
  bool started = false;
  std::uint64_t sample = 0;  // index of the sample: the noise stream's counter
  double prev_angle = 0.0, rate = 0.0;
  std::array<double, kMaxSensorDelay + 1> ring{};  // past readings, for the delay
  double prev_thigh_rate = 0.0, thigh_acc = 0.0;
};

struct KneeReading {
  double angle_rad, rate_rad_s;
};
struct ThighReading {
  double angle_rad, rate_rad_s, acc_rad_s2;
};

double quantise(const SensorParams& p, double angle_rad);
// A standard normal draw that depends only on (seed, stream, counter): the same
// run gives the same noise whatever else happens in the process.
double gaussianNoise(std::uint64_t seed, std::uint64_t stream, std::uint64_t counter);
// One sample of the knee: noise, quantisation, delay, differentiation, filter.
// Call before senseThigh in each sample (it advances the sample counter).
KneeReading senseKnee(const SensorParams& p, SensorMemory& mem, double true_angle_rad, double dt_s);
// The thigh as the controller sees it, from its true angle and derivatives.
ThighReading senseThigh(const SensorParams& p, SensorMemory& mem, double angle, double rate, double acc, double dt_s);

}  // namespace mrknee::controllers
