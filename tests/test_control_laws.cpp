// Issue 3 checks of the controllers on the simulated knee: tracking on an ideal
// actuator (bounds derived below), finite-time sliding, sampling, noise seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "base/units.h"
#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "controllers/fsm_law.h"
#include "controllers/laws.h"
#include "controllers/sensor.h"
#include "gaits/gaits.h"

using namespace mrknee;

namespace {

// The ideal test plant: the wanted torque applied exactly, an ideal angle
// sensor, the damper and the end stops out of the way.
biomech::Scenario idealPlant(const std::string& law) {
  biomech::Scenario s;
  s.controller.type = law;
  s.controller.actuator = biomech::Actuator::IdealTorque;
  s.sensor.adc_bits = 0;
  s.sensor.velocity_cutoff_hz = 1000;
  s.knee_stops.enabled = false;
  return s;
}

double maxAbsError(const biomech::RunResult& r) {
  return std::max(r.metrics.max_pos_error_deg, -r.metrics.max_neg_error_deg) * kRadPerDeg;
}

// The torque the reference needs (MODEL.md's equation on the reference) and
// the largest rate at which it changes, sampled finely over one cycle.
struct ReferenceTorque {
  double max_abs_nm = 0, max_rate_nm_s = 0, max_shank_acc = 0;
};
ReferenceTorque referenceTorque(const biomech::Scenario& s) {
  const double cycle = biomech::resolveDefaults(s).gait.cycle_s;
  const gaits::GaitReference ref(gaits::builtinGait(s.gait.source), cycle);
  const controllers::NominalModel nom = biomech::nominalModel(s);
  auto tau = [&](double t) {
    const auto j = ref.at(t);
    const auto k = controllers::shankTerms(nom, j.thigh, j.shank(), j.thigh_d);
    return k.m21 * j.thigh_dd + k.m22 * j.shank_dd() + k.c2 + k.g2;
  };
  ReferenceTorque out;
  const double h = 1e-4;
  for (double t = 0; t < cycle; t += h) {
    out.max_abs_nm = std::max(out.max_abs_nm, std::abs(tau(t)));
    out.max_rate_nm_s = std::max(out.max_rate_nm_s, std::abs(tau(t + h) - tau(t)) / h);
    out.max_shank_acc = std::max(out.max_shank_acc, std::abs(ref.at(t).shank_dd()));
  }
  return out;
}

double m22(const biomech::Scenario& s) { return s.shank.inertia_kgm2 + s.shank.mass_kg * s.shank.com_m * s.shank.com_m; }

// With an exact model and an exact angle, the torque misses the continuous law's
// by two things. The zero-order hold acts up to T late: at most max|tau'| T. The
// measured rate lags the true one by the backward difference (T/2) and the
// filter's time constant, so it is off by up to that lag times max|theta2''|,
// which the law multiplies by its gain on e' (N m s/rad).
double residualTorque(const biomech::Scenario& s, double gain_on_rate) {
  const double T = 1 / s.controller.rate_hz, lag = T / 2 + 1 / (2 * M_PI * s.sensor.velocity_cutoff_hz);
  const ReferenceTorque ref = referenceTorque(s);
  return ref.max_rate_nm_s * T + gain_on_rate * lag * ref.max_shank_acc;
}
}  // namespace

TEST(ControlLaws, ComputedTorqueTracksWithinTheSamplingBound) {
  // Critically damped error dynamics M22 (e'' + kd e' + kp e) = r(t) have a
  // non-negative impulse response of area 1 / (M22 kp): |e| <= R / (M22 kp).
  const auto s = idealPlant("pd-ct");
  const auto& g = s.controller.pd_ct;
  const double bound = residualTorque(s, m22(s) * g.kd_per_s) / (m22(s) * g.kp_per_s2);
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  std::printf("  pd-ct on the ideal actuator: max |e| %.4f rad, bound %.4f rad\n", maxAbsError(r), bound);
  EXPECT_LT(maxAbsError(r), bound);
}

TEST(ControlLaws, SmcTracksWithinItsBoundaryLayerBound) {
  // Inside the boundary layer the SMC is linear: M22 S' = -(k / phi) S + r, so
  // |S| <= R phi / k, and S = lambda e + e' gives |e| <= |S|max / lambda.
  const auto s = idealPlant("smc");
  const auto& g = s.controller.smc;
  const double gain = m22(s) * g.lambda_per_s + g.k_nm / g.boundary_rad_s;
  const double bound = residualTorque(s, gain) * g.boundary_rad_s / g.k_nm / g.lambda_per_s;
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  std::printf("  smc on the ideal actuator: max |e| %.4f rad, bound %.4f rad\n", maxAbsError(r), bound);
  EXPECT_LT(maxAbsError(r), bound);
}

TEST(ControlLaws, PdTracksWithinItsLinearBound) {
  // PD without a model must supply the whole reference torque from the error:
  // M22 e'' + kd e' + kp e = tau_ref, so |e| <= max|tau_ref| * integral |h|, with
  // h the impulse response of 1 / (M22 s^2 + kd s + kp) (underdamped here:
  // integral |h| = coth(pi sigma / (2 omega_d)) / kp).
  const auto s = idealPlant("pd");
  const double M = m22(s), kp = s.controller.pd.kp_nm_per_rad, kd = s.controller.pd.kd_nms_per_rad;
  const double sigma = kd / (2 * M), wd = std::sqrt(kp / M - sigma * sigma);
  const double bound = referenceTorque(s).max_abs_nm / (kp * std::tanh(M_PI * sigma / (2 * wd)));
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  std::printf("  pd on the ideal actuator: max |e| %.4f rad, bound %.4f rad\n", maxAbsError(r), bound);
  EXPECT_LT(maxAbsError(r), bound);
}

TEST(ControlLaws, SosmcReachesTheSlidingSurfaceInFiniteTime) {
  // Started 5 deg off its reference. With the exact model, M22 S' = -M22 eps
  // sgn(S) - mu1 int sgn S - mu2 |S|^0.5 sgn S + r, |r| <= R. While sgn S holds,
  // |S| falls at least at b + a t with b = eps - R / M22 and a = mu1 / M22 (the
  // super-twisting integral grows), so it reaches 0 by the root of
  // a t^2 / 2 + b t = |S0|; after that the discrete switching holds it in a band.
  auto s = idealPlant("sosmc");
  s.initial_knee_offset_rad = 5 * kRadPerDeg;
  const auto& g = s.controller.sosmc;
  const double b = g.eps_rad_s2 - residualTorque(s, m22(s) * g.lambda_per_s) / m22(s), a = g.mu1_nm_per_s / m22(s);
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  const double s0 = std::abs(r.rows.at(1).sliding_surface);
  const double t_bound = (-b + std::sqrt(b * b + 2 * a * s0)) / a;
  // The band: the measured S carries the rate's lag error (lag times
  // max|theta2''|), and within one held sample S drifts by at most (eps + R/M22) T.
  const double T = 1 / s.controller.rate_hz, lag = T / 2 + 1 / (2 * M_PI * s.sensor.velocity_cutoff_hz);
  const double band = lag * referenceTorque(s).max_shank_acc + 2 * (2 * g.eps_rad_s2 - b) * T;
  double t_reach = -1, worst_after = 0;
  // Reaching S = 0: the first sign change of the sampled S.
  const double sign0 = r.rows.at(1).sliding_surface > 0 ? 1 : -1;
  for (const auto& row : r.rows) {
    if (row.time_s <= 0) continue;
    if (t_reach < 0 && row.sliding_surface * sign0 <= 0) t_reach = row.time_s;
    if (t_reach >= 0) worst_after = std::max(worst_after, std::abs(row.sliding_surface));
  }
  std::printf("  sosmc: |S0| %.3f rad/s, S = 0 at %.3f s (bound %.3f s), then max |S| %.4f (band %.4f)\n", s0, t_reach,
              t_bound, worst_after, band);
  ASSERT_GE(t_reach, 0);
  EXPECT_LE(t_reach, t_bound);
  EXPECT_LT(worst_after, band);
}

TEST(ControlLaws, At200HzTheHeldCommandChangesOnlyEvery5ms) {
  biomech::Scenario s;
  s.controller.rate_hz = 200;
  s.sim.cycles = 1;
  const biomech::KneeModel model(s);
  SimTK::RungeKuttaMersonIntegrator integ(model.system());
  integ.setAccuracy(1e-6);
  SimTK::TimeStepper ts(model.system(), integ);
  ts.initialize(model.initialState());
  double last = model.damper().command(ts.getState());
  int changes = 0;
  for (int ms = 1; ms <= 1000; ++ms) {
    ts.stepTo(ms * 1e-3 + 1e-9);  // just past each millisecond, after any event there
    const double now = model.damper().command(ts.getState());
    if (now != last) {
      ++changes;
      EXPECT_EQ(ms % 5, 0) << "command changed at " << ms << " ms";
    }
    last = now;
  }
  EXPECT_GT(changes, 20);  // it does update (the SOSMC's current varies over a cycle)
}

TEST(ControlLaws, NoiseRepeatsWithItsSeedAndDiffersWithAnother) {
  biomech::Scenario s;
  s.sim.cycles = 1;
  s.sensor.noise_rad = 0.5 * kRadPerDeg;
  s.sensor.delay_samples = 2;
  s.sensor.thigh_source = "imu";
  s.sensor.imu_angle_noise_rad = 0.3 * kRadPerDeg;
  s.sensor.imu_rate_noise_rad_s = 2 * kRadPerDeg;
  const auto a = biomech::run(s), b = biomech::run(s);
  s.sensor.seed = 2;
  const auto c = biomech::run(s);
  ASSERT_TRUE(a.complete && b.complete && c.complete);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_EQ(a.rows[i].knee_deg, b.rows[i].knee_deg);
    EXPECT_EQ(a.rows[i].current_cmd_a, b.rows[i].current_cmd_a);
    differ += a.rows[i].current_cmd_a != c.rows[i].current_cmd_a;
  }
  EXPECT_GT(differ, a.rows.size() / 10);
}

TEST(ControlLaws, SensorDelayShiftsTheReadingByWholeSamples) {
  controllers::SensorParams p;
  p.adc_bits = 0;
  p.delay_samples = 3;
  controllers::SensorMemory mem;
  std::vector<double> seen;
  for (int k = 0; k < 10; ++k) seen.push_back(controllers::senseKnee(p, mem, 0.1 * k, 1e-3).angle_rad);
  for (int k = 3; k < 10; ++k) EXPECT_DOUBLE_EQ(seen[k], 0.1 * (k - 3));
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(seen[k], 0.0);  // held at the first reading
}

TEST(ControlLaws, FsmSwitchesThroughItsFourStates) {
  using controllers::FsmState;
  const controllers::FsmParams p;
  controllers::Measurement m;
  m.gait_percent = 5, m.knee_rad = 0.2, m.knee_d = 0.5;
  EXPECT_EQ(controllers::FsmLaw::next(p, FsmState::StanceFlexion, m, 4), FsmState::StanceFlexion);
  m.knee_d = -0.5;
  EXPECT_EQ(controllers::FsmLaw::next(p, FsmState::StanceFlexion, m, 4), FsmState::StanceExtension);
  m.gait_percent = 61;
  EXPECT_EQ(controllers::FsmLaw::next(p, FsmState::StanceExtension, m, 60), FsmState::EarlySwing);
  m.knee_rad = 1.0, m.knee_d = 1.0;
  EXPECT_EQ(controllers::FsmLaw::next(p, FsmState::EarlySwing, m, 60), FsmState::EarlySwing);
  m.knee_d = -1.0;
  EXPECT_EQ(controllers::FsmLaw::next(p, FsmState::EarlySwing, m, 60), FsmState::LateSwing);
  m.gait_percent = 1;  // the clock wrapped: heel strike
  EXPECT_EQ(controllers::FsmLaw::next(p, FsmState::LateSwing, m, 99.9), FsmState::StanceFlexion);
}

TEST(ControlLaws, BpnnInverseRunsTheSosmcLikeTheExactInverse) {
  // The network's current differs from the exact one by its validation error
  // (about 0.01 A, far below the 2 A range), so tracking must barely change.
  const std::string cache = (std::filesystem::temp_directory_path() / "mrknee_test_bpnn_cache").string();
  ::setenv("MRKNEE_CACHE_DIR", cache.c_str(), 1);
  biomech::Scenario s;
  s.sim.cycles = 2;
  const auto exact = biomech::run(s);
  s.controller.inverse = biomech::Inverse::Bpnn;
  const auto net = biomech::run(s);
  ASSERT_TRUE(exact.complete && net.complete);
  std::printf("  swing RMS error: exact inverse %.3f deg, bpnn %.3f deg\n", exact.metrics.swing_rms_error_deg,
              net.metrics.swing_rms_error_deg);
  EXPECT_NEAR(net.metrics.swing_rms_error_deg, exact.metrics.swing_rms_error_deg, 0.5);
  EXPECT_NEAR(net.metrics.peak_knee_flexion_deg, exact.metrics.peak_knee_flexion_deg, 1.0);
  std::filesystem::remove_all(cache);
}

TEST(ControlLaws, SuperTwistingSmoothsTheWantedTorqueOnTheDamper) {
  // On the MR damper with the default sensor, the SOSMC's wanted torque varies
  // less than the first-order SMC's (its switching acts through an integral and
  // |S|^0.5, the SMC's through a steep boundary layer) while the two track the
  // swing within 1.5 deg RMS of each other. The current's variation is not the
  // place to see it: it is set by the passivity flips between 0 A and Imax (README).
  biomech::Scenario s;
  const auto sosmc = biomech::run(s);
  s.controller.type = "smc";
  const auto smc = biomech::run(s);
  ASSERT_TRUE(sosmc.complete && smc.complete);
  std::printf("  torque TV per cycle: sosmc %.1f, smc %.1f N m; swing RMS %.2f, %.2f deg\n",
              sosmc.metrics.desired_torque_tv_per_cycle_nm, smc.metrics.desired_torque_tv_per_cycle_nm,
              sosmc.metrics.swing_rms_error_deg, smc.metrics.swing_rms_error_deg);
  EXPECT_LT(sosmc.metrics.desired_torque_tv_per_cycle_nm, 0.85 * smc.metrics.desired_torque_tv_per_cycle_nm);
  EXPECT_NEAR(sosmc.metrics.swing_rms_error_deg, smc.metrics.swing_rms_error_deg, 1.5);
}
