// The pylon load sensor of a walking knee: axial force and the ground
// reaction's moment about the knee axis, read like the knee potentiometer
// (sensor.h: Gaussian noise, an ADC, a delay of whole samples), and the gait
// events a microprocessor knee derives from them. Every stance control law of
// the field needs such a sensor (GAIT_RIG.md, "Stance control in the field").
// Pure functions: the memory is a plain, fixed-size struct that lives in a
// Simbody discrete variable next to SensorMemory.
#pragma once

#include <array>
#include <cstdint>

namespace mrknee::controllers {

// Measurement::gait_event holds these as an int.
enum class GaitEvent { None = 0, HeelStrike = 1, FootFlat = 2, HeelOff = 3, ToeOff = 4 };

// "heel_strike", "foot_flat", "heel_off", "toe_off"; "" for None.
const char* gaitEventName(GaitEvent e);

struct LoadSensorParams {
  // Noise before the ADC, standard deviations. 0: the scenario opts in, as for
  // the potentiometer (sensor.noise_deg).
  double axial_noise_n = 0.0;
  double moment_noise_nm = 0.0;
  int adc_bits = 12;  // as the potentiometer's ADC (sensor.h); 0 = ideal
  // Bipolar full scales: readings are clamped to +-full scale, LSB = 2 FS / 2^bits.
  // 4000 N is 5.4 body weights of a 75 kg person, above the 1.6 to 2.75 BW
  // first peaks of the walking prototype (GAIT_RIG.md); 200 N m is above one
  // body weight (736 N) at the toe sphere, 0.16 m forward: 118 N m.
  // 12 bits give 1.95 N and 0.098 N m per LSB.
  double axial_full_scale_n = 4000.0;
  double moment_full_scale_nm = 200.0;
  int delay_samples = 0;  // transport delay, whole samples (at most kMaxLoadSensorDelay)

  // The gait-event detector, on the sensed (noisy, quantised, delayed) values.
  // Heel strike: the axial load rises past heel_strike_bw body weights. Toe-off:
  // it falls below toe_off_bw, LegSim's stance/swing switch (Driessen et al.
  // 2023, Wearable Technologies, doi 10.1017/wtc.2023.6: 0.05 BW at 200 Hz). The
  // gap between the two is the hysteresis: a load wandering inside it (a
  // swinging foot's inertia, noise) gives no event. 0.1 BW = twice LegSim's.
  double heel_strike_bw = 0.10;
  double toe_off_bw = 0.05;
  // Foot flat and heel off from the estimated centre of pressure
  // d = -pylon_moment / axial (m, forward of the pylon axis; strictly where the
  // reaction's line of action passes at knee height, which is the CoP when the
  // shear is small). The foot's heel sphere sits at -0.05 m and its toe at
  // +0.16 m from the ankle (scenario.h FootParams): d near the heel at heel
  // strike, past 0 once the forefoot is loaded (foot flat), past 0.09 m, about
  // two thirds of the way to the toe sphere, once the heel has lifted.
  double foot_flat_cop_m = 0.0;
  double heel_off_cop_m = 0.09;
  // Below this load d is not trusted: a 1 N m moment error at 0.2 BW (150 N for
  // 75 kg) is a 7 mm CoP error; at the 0.1 BW of heel strike it would be 14 mm.
  double cop_min_load_bw = 0.2;
};

constexpr int kMaxLoadSensorDelay = 32;  // as kMaxSensorDelay (sensor.h)

// The detector's position in a stance; events come in this order, each once.
enum class StancePhase : int { Swing = 0, Loading = 1, FootFlat = 2, HeelOff = 3 };

struct LoadSensorMemory {
  bool started = false;
  std::uint64_t sample = 0;  // index of the sample: the noise streams' counter
  std::array<double, kMaxLoadSensorDelay + 1> axial_ring{}, moment_ring{};  // past readings, for the delay
  StancePhase phase = StancePhase::Swing;
};

struct LoadReading {
  double axial_n, moment_nm;  // what the controller sees (noisy, quantised, delayed)
  GaitEvent event;            // detected at this sample, else None
  bool loaded;                // between a heel strike and the next toe-off
};

// A reading through a bipolar ADC of full_scale: clamped, rounded to the LSB
// (adc_bits 0: unchanged).
double quantiseBipolar(double value, double full_scale, int adc_bits);

// The centre-of-pressure estimate d = -moment / axial (m); 0 for a load <= 0.
double copEstimate(double axial_n, double moment_nm);

// One sample: noise (seeded, streams of its own), ADC, delay, then the detector.
// Call once per controller sample; a leg loaded at the first sample gives a heel
// strike there (the detector starts in swing). A body weight <= 0 detects nothing.
LoadReading senseLoad(const LoadSensorParams& p, long long seed, LoadSensorMemory& mem, double true_axial_n,
                      double true_moment_nm, double body_weight_n);

}  // namespace mrknee::controllers
