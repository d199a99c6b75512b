// The pylon load sensor (controllers/load_sensor.h): ADC, delay, noise, and the
// gait-event detector on a synthetic stance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "controllers/load_sensor.h"

using namespace mrknee;
using controllers::GaitEvent;

namespace {
constexpr double kBw = 736.0;  // 75 kg

struct Event {
  int sample;
  GaitEvent event;
};
}  // namespace

TEST(LoadSensor, NoiseFreeReadingIsTheTruthWithinHalfAnLsb) {
  const controllers::LoadSensorParams p;  // 12 bits, +-4000 N, +-200 N m
  const double lsb_axial = 2 * p.axial_full_scale_n / 4096, lsb_moment = 2 * p.moment_full_scale_nm / 4096;
  controllers::LoadSensorMemory mem;
  int off_grid = 0;
  for (int k = 0; k < 2000; ++k) {
    // Values across the range, not on the LSB grid.
    const double axial = -3900 + 7800.0 * k / 1999 + 0.37, moment = 190 * std::sin(0.013 * k);
    const auto r = controllers::senseLoad(p, 1, mem, axial, moment, kBw);
    EXPECT_LE(std::abs(r.axial_n - axial), lsb_axial / 2 + 1e-9) << k;
    EXPECT_LE(std::abs(r.moment_nm - moment), lsb_moment / 2 + 1e-9) << k;
    // On the grid: a whole number of LSBs (so the ADC really quantises).
    EXPECT_NEAR(r.axial_n / lsb_axial, std::round(r.axial_n / lsb_axial), 1e-9);
    off_grid += r.axial_n != axial;
  }
  EXPECT_GT(off_grid, 1900);  // the truth itself is almost never on the grid
  // Beyond the full scale the converter saturates at its extreme codes.
  controllers::LoadSensorMemory m2;
  EXPECT_DOUBLE_EQ(controllers::senseLoad(p, 1, m2, 9000, -900, kBw).axial_n, p.axial_full_scale_n - lsb_axial);
  EXPECT_DOUBLE_EQ(controllers::senseLoad(p, 1, m2, 9000, -900, kBw).moment_nm, -p.moment_full_scale_nm);
  // adc_bits 0: ideal.
  controllers::LoadSensorParams ideal;
  ideal.adc_bits = 0;
  controllers::LoadSensorMemory m3;
  EXPECT_DOUBLE_EQ(controllers::senseLoad(ideal, 1, m3, 123.456, -7.89, kBw).axial_n, 123.456);
}

TEST(LoadSensor, DelayShiftsByExactlyNSamples) {
  for (int n : {0, 1, 5, controllers::kMaxLoadSensorDelay}) {
    controllers::LoadSensorParams p;
    p.adc_bits = 0;
    p.delay_samples = n;
    controllers::LoadSensorMemory mem;
    std::vector<double> axial, moment;
    for (int k = 0; k < 100; ++k) {
      const auto r = controllers::senseLoad(p, 1, mem, 10.0 * k + 5, -0.5 * k - 1, kBw);
      axial.push_back(r.axial_n);
      moment.push_back(r.moment_nm);
    }
    for (int k = n; k < 100; ++k) {
      EXPECT_DOUBLE_EQ(axial[k], 10.0 * (k - n) + 5) << "delay " << n << " sample " << k;
      EXPECT_DOUBLE_EQ(moment[k], -0.5 * (k - n) - 1) << "delay " << n << " sample " << k;
    }
    for (int k = 0; k < n; ++k) EXPECT_DOUBLE_EQ(axial[k], 5.0);  // held at the first reading
  }
}

TEST(LoadSensor, NoiseHasTheConfiguredStandardDeviation) {
  controllers::LoadSensorParams p;
  p.adc_bits = 0;  // the ADC's own uniform error (LSB^2/12) would add to the variance
  p.axial_noise_n = 20.0;
  p.moment_noise_nm = 1.5;
  controllers::LoadSensorMemory mem;
  const int n = 20000;
  double sa = 0, saa = 0, sm = 0, smm = 0, sam = 0;
  for (int k = 0; k < n; ++k) {
    const auto r = controllers::senseLoad(p, 7, mem, 500.0, -10.0, kBw);
    const double a = r.axial_n - 500.0, m = r.moment_nm + 10.0;
    sa += a, saa += a * a, sm += m, smm += m * m, sam += a * m;
  }
  const double sd_a = std::sqrt(saa / n - (sa / n) * (sa / n)), sd_m = std::sqrt(smm / n - (sm / n) * (sm / n));
  // The sample SD of n normal draws has a standard error of sigma / sqrt(2 n),
  // 0.5 % here; 4 standard errors is 2 %. The mean's standard error is sigma / sqrt(n).
  EXPECT_NEAR(sd_a, 20.0, 4 * 20.0 / std::sqrt(2.0 * n));
  EXPECT_NEAR(sd_m, 1.5, 4 * 1.5 / std::sqrt(2.0 * n));
  EXPECT_NEAR(sa / n, 0.0, 4 * 20.0 / std::sqrt(n));
  EXPECT_NEAR(sm / n, 0.0, 4 * 1.5 / std::sqrt(n));
  // The two channels draw from separate streams: uncorrelated (SE of r is 1/sqrt(n)).
  const double r = (sam / n - sa / n * sm / n) / (sd_a * sd_m);
  EXPECT_LT(std::abs(r), 4 / std::sqrt(n));
  // The same seed repeats exactly; another seed differs.
  controllers::LoadSensorMemory a, b, c;
  for (int k = 0; k < 10; ++k) {
    const double x = controllers::senseLoad(p, 7, a, 500, 0, kBw).axial_n;
    EXPECT_DOUBLE_EQ(x, controllers::senseLoad(p, 7, b, 500, 0, kBw).axial_n);
    EXPECT_NE(x, controllers::senseLoad(p, 8, c, 500, 0, kBw).axial_n);
  }
}

namespace {
// A synthetic stance sampled at 1 kHz: 20 samples of swing, the load rising
// linearly to 1 BW over 97 samples, held for 401, falling to 0 over 97, then 50
// samples of swing. The CoP moves linearly from the heel sphere (-0.05 m) to the
// toe sphere (+0.16 m) over the 595 samples of contact. (Odd lengths, so that no
// threshold falls exactly on a sample.)
constexpr int kSwing = 20, kRise = 97, kHold = 401, kFall = 97, kAfter = 50;
constexpr int kContact = kRise + kHold + kFall;

double loadAt(int k) {
  const int c = k - kSwing;
  if (c < 0 || c >= kContact) return 0.0;
  if (c < kRise) return kBw * c / kRise;
  if (c < kRise + kHold) return kBw;
  return kBw * (kContact - c) / kFall;
}
double copAt(int k) { return -0.05 + 0.21 * std::clamp(k - kSwing, 0, kContact) / kContact; }

std::vector<Event> runStance(const controllers::LoadSensorParams& p, long long seed, int strides = 1) {
  controllers::LoadSensorMemory mem;
  std::vector<Event> events;
  const int n = kSwing + kContact + kAfter;
  for (int k = 0; k < strides * n; ++k) {
    const double f = loadAt(k % n), d = copAt(k % n);
    const auto r = controllers::senseLoad(p, seed, mem, f, -d * f, kBw);
    if (r.event != GaitEvent::None) events.push_back({k, r.event});
  }
  return events;
}

// The first sample where the condition holds, from the synthetic profile.
template <typename F>
int firstSample(F cond) {
  for (int k = 0; k < kSwing + kContact + kAfter; ++k)
    if (cond(k)) return k;
  return -1;
}
}  // namespace

TEST(LoadSensor, DetectorGivesEachEventOnceInOrderOnAStance) {
  controllers::LoadSensorParams p;
  p.adc_bits = 0;  // exact samples to compare with
  const auto events = runStance(p, 1);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].event, GaitEvent::HeelStrike);
  EXPECT_EQ(events[1].event, GaitEvent::FootFlat);
  EXPECT_EQ(events[2].event, GaitEvent::HeelOff);
  EXPECT_EQ(events[3].event, GaitEvent::ToeOff);
  // The expected samples, from the thresholds on the profile: heel strike where
  // the load first exceeds 0.1 BW (contact sample 10 > 9.7), foot flat where the
  // CoP first reaches 0 (0.05 of 0.21 m: contact sample 142 > 141.7, the load long
  // past 0.2 BW), heel off where it reaches 0.09 m (2/3 of 595: 397), toe-off where
  // the load falls below 0.05 BW (4 samples before the end: 4/97 < 0.05 < 5/97).
  const int hs = firstSample([](int k) { return loadAt(k) > 0.1 * kBw; });
  const int ff = firstSample([](int k) { return loadAt(k) >= 0.2 * kBw && copAt(k) >= 0.0; });
  const int ho = firstSample([](int k) { return loadAt(k) >= 0.2 * kBw && copAt(k) >= 0.09; });
  const int to = firstSample([](int k) { return k > kSwing + kRise && loadAt(k) < 0.05 * kBw; });
  EXPECT_EQ(hs, kSwing + 10);
  EXPECT_EQ(ff, kSwing + 142);
  EXPECT_EQ(ho, kSwing + 397);
  EXPECT_EQ(to, kSwing + kContact - 4);
  EXPECT_EQ(events[0].sample, hs);
  EXPECT_EQ(events[1].sample, ff);
  EXPECT_EQ(events[2].sample, ho);
  EXPECT_EQ(events[3].sample, to);
  // Three strides: the same four events, once each per stance.
  const auto three = runStance(p, 1, 3);
  ASSERT_EQ(three.size(), 12u);
  const int n = kSwing + kContact + kAfter;
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(three[i].event, events[i % 4].event) << i;
    EXPECT_EQ(three[i].sample, events[i % 4].sample + n * (i / 4)) << i;
  }
  // Names for the time series.
  EXPECT_STREQ(controllers::gaitEventName(GaitEvent::HeelStrike), "heel_strike");
  EXPECT_STREQ(controllers::gaitEventName(GaitEvent::FootFlat), "foot_flat");
  EXPECT_STREQ(controllers::gaitEventName(GaitEvent::HeelOff), "heel_off");
  EXPECT_STREQ(controllers::gaitEventName(GaitEvent::ToeOff), "toe_off");
  EXPECT_STREQ(controllers::gaitEventName(GaitEvent::None), "");
}

TEST(LoadSensor, DetectorDelayedWithTheSensorAndQuantisedStillInOrder) {
  controllers::LoadSensorParams p;  // the default 12-bit ADC
  p.delay_samples = 4;
  p.axial_noise_n = 2.0;
  p.moment_noise_nm = 0.2;
  controllers::LoadSensorParams exact;
  exact.adc_bits = 0;
  const auto ref = runStance(exact, 1);
  const auto events = runStance(p, 3);
  ASSERT_EQ(events.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(events[i].event, ref[i].event);
    // 4 samples late, give or take what 2 N of noise and an LSB move a crossing:
    // the load changes by 7.6 N and the CoP by 0.35 mm per sample.
    EXPECT_NEAR(events[i].sample, ref[i].sample + 4, 3) << controllers::gaitEventName(ref[i].event);
  }
}

TEST(LoadSensor, NoEventFromNoiseInsideTheHysteresis) {
  // A load wandering between the toe-off (0.05 BW) and heel-strike (0.1 BW)
  // thresholds, with noise of 0.004 BW (6 SD from either edge), in swing and then
  // in stance, and a CoP wandering about the foot-flat threshold after foot flat.
  controllers::LoadSensorParams p;
  p.axial_noise_n = 0.004 * kBw;
  p.moment_noise_nm = 1.0;
  controllers::LoadSensorMemory mem;
  std::vector<Event> events;
  auto feed = [&](int k0, int n, double load_bw, double cop_m) {
    for (int k = k0; k < k0 + n; ++k) {
      const double f = load_bw * kBw;
      const auto r = controllers::senseLoad(p, 11, mem, f, -cop_m * f, kBw);
      if (r.event != GaitEvent::None) events.push_back({k, r.event});
    }
  };
  feed(0, 5000, 0.075, -0.05);  // swing: no heel strike
  EXPECT_TRUE(events.empty()) << "swing: " << controllers::gaitEventName(events.front().event);
  feed(5000, 1, 1.0, -0.05);  // heel strike
  feed(5001, 1, 1.0, 0.01);   // foot flat (the CoP noise is 1 N m / 736 N = 1.4 mm)
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].event, GaitEvent::HeelStrike);
  EXPECT_EQ(events[1].event, GaitEvent::FootFlat);
  feed(5002, 5000, 1.0, 0.0);      // the CoP dithers about the foot-flat threshold: no second foot flat
  // Light stance: no toe-off; and a CoP past heel off (0.12 m) is not trusted below 0.2 BW.
  feed(10002, 5000, 0.075, 0.12);
  EXPECT_EQ(events.size(), 2u);
  feed(15002, 1, 0.0, 0.0);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[2].event, GaitEvent::ToeOff);  // a short stance skips heel off
}
