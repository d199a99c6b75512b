// The accuracy contract of the fixed-step path (biomech/fixed_step.h): the same
// scenario integrated by RK-Merson at accuracy 1e-8 (error-controlled, its own
// realizations; 1e-8 and 1e-10 agree to 1e-6 deg here) is the independent
// reference.
//
// Why the contract runs with an ideal knee sensor (sensor.adc_bits 0): with the
// default 12-bit potentiometer the closed loop is discontinuous in the state. A
// knee angle on one side of an ADC step or the other changes the rate estimate
// by a whole step over a sample, and from then on the run follows another
// branch. RK-Merson at 1e-8 itself, started 1e-6 deg away, moves 0.48 deg from
// its unperturbed run (TwelveBitLoopAmplifiesAMicrodegree below), so no
// integrator, exact or not, can promise 0.05 deg there. Without the ADC the loop
// is continuous except at isolated command flips, and the deviation measures
// the integration. Measured (fixed-rk2, 1 ms): 0.0024 deg at 1 kHz, 0.0028 deg at
// 200 Hz, 0.0044 deg at 50 Hz; Bouc-Wen needs 0.1 ms sub-steps (9e-5 deg); with
// the 12-bit sensor 0.32 deg (1 kHz), the branch effect above. Walking (mode
// walk, contact): 9.7 deg at 1 ms and 0.88 deg at 0.25 ms sub-steps with the
// 12-bit sensor, where RK-Merson at its default 1e-6 is itself 1.9 deg from 1e-8:
// walking stays on rk-merson.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "biomech/noise_floor.h"
#include "biomech/run.h"
#include "biomech/scenario.h"
#include "geometry/geometry.h"

namespace b = mrknee::biomech;

namespace {

constexpr double kKneeContractDeg = 0.05;
constexpr double kMeanCurrentContractA = 0.01;  // 1/200 of Imax, on average over the samples

b::RunResult runWith(b::Scenario s, b::IntegratorKind integrator, double step_s = 1e-3) {
  s.sim.integrator = integrator;
  s.sim.fixed_step_s = step_s;
  if (integrator == b::IntegratorKind::RkMerson) s.sim.accuracy = 1e-8;
  b::RunResult r = b::run(s);
  EXPECT_TRUE(r.complete) << b::integratorName(integrator) << ": " << r.failure;
  return r;
}

b::Scenario idealSensor() {
  b::Scenario s;
  s.sensor.adc_bits = 0;
  return s;
}

double maxKneeDeviationDeg(const b::RunResult& a, const b::RunResult& f) {
  double d = 0;
  for (size_t i = 0; i < std::min(a.rows.size(), f.rows.size()); ++i)
    d = std::max(d, std::abs(a.rows[i].knee_deg - f.rows[i].knee_deg));
  return d;
}

// Largest moment arm |dL/dtheta| (m/rad) over the knee's range: the damper
// length moves at most this much per radian of knee.
double maxMomentArm(const b::Scenario& s) {
  const auto st = mrknee::geometry::stationsOf(s.linkage);
  double r = 0;
  for (double k = 0; k <= 140; k += 0.5)
    r = std::max(r, std::abs(mrknee::geometry::damperKinematics(st, k * M_PI / 180).moment_arm_m));
  return r;
}

// The contract, and every metric within a tolerance derived from it. With
// d = 0.05 deg the bound on |knee_fast - knee_ref| at every sample:
//  - the error metrics (max, min, RMS of knee - reference over the same samples,
//    the error at a checkpoint sample) and the peak flexion are 1-Lipschitz in
//    the sup norm (|max x - max y| <= max |x - y|; |rms x - rms y| <= rms(x - y)
//    by the triangle inequality), so each is within d;
//  - the peak's instant: near a smooth peak knee(t) = peak - c (t - tp)^2 / 2,
//    so a shift of d moves the arg max by at most sqrt(2 d / c); at the swing
//    peak c is about (2 pi 2 Hz)^2 x 30 deg = 4700 deg/s^2: 4.6 ms, 0.5 % of the
//    1 s cycle;
//  - the damper length is a function of the knee with slope the moment arm, so
//    its min and max are within r_max d;
//  - the coil current is bounded by its own contract, mean |di| <= 0.01 A over
//    the samples (single samples may flip where the passivity decision or the
//    saturation edge is met; a flip is a held command, which the lag spreads
//    over tau). E = sum R i^2 dt and |i_a^2 - i_b^2| <= 2 Imax |i_a - i_b|, so
//    per cycle |dE| <= 2 R Imax mean|di| T;
//  - the saturated fraction: a sample's saturation changes only with its
//    command; the share of samples whose command moves by more than 1 % of Imax
//    bounds it, and is checked here to be under 1 %;
//  - total variations: |TV(a) - TV(b)| <= TV(a - b) <= 2 sum |a_k - b_k|, the
//    bound computed from the rows over the evaluated window (per cycle);
//  - the peak force: |max |F_a| - max |F_b|| <= max |F_a - F_b| over the rows.
void expectContract(const b::Scenario& s, const b::RunResult& ref, const b::RunResult& fast) {
  ASSERT_EQ(ref.rows.size(), fast.rows.size());
  for (size_t i = 0; i < ref.rows.size(); ++i) ASSERT_EQ(ref.rows[i].time_s, fast.rows[i].time_s) << i;
  const double d = kKneeContractDeg;
  EXPECT_LE(maxKneeDeviationDeg(ref, fast), d);

  const b::Metrics& a = ref.metrics;
  const b::Metrics& f = fast.metrics;
  const b::Scenario r = b::resolveDefaults(s);
  double sum_di = 0, sum_dc = 0, sum_dtau = 0, max_df = 0;
  int moved = 0, n_eval = 0;
  for (size_t i = 0; i < ref.rows.size(); ++i) {
    const b::SampleRow &x = ref.rows[i], &y = fast.rows[i];
    sum_di += std::abs(x.current_a - y.current_a);
    if (std::abs(x.current_cmd_a - y.current_cmd_a) > 0.01 * r.damper.i_max_a) ++moved;
    if (x.time_s < a.eval_start_s - 1e-9) continue;
    ++n_eval;
    sum_dc += std::abs(x.current_cmd_a - y.current_cmd_a);
    if (!std::isnan(x.desired_torque_nm)) sum_dtau += std::abs(x.desired_torque_nm - y.desired_torque_nm);
    max_df = std::max(max_df, std::abs(x.damper_force_n - y.damper_force_n));
  }
  const double n = static_cast<double>(ref.rows.size());
  const double mean_di = sum_di / n;
  EXPECT_LE(mean_di, kMeanCurrentContractA);
  EXPECT_LE(moved / n, 0.01);

  for (auto [name, x, y] : {std::tuple{"max_pos_error", a.max_pos_error_deg, f.max_pos_error_deg},
                            {"max_neg_error", a.max_neg_error_deg, f.max_neg_error_deg},
                            {"rms_error", a.rms_error_deg, f.rms_error_deg},
                            {"swing_max_pos_error", a.swing_max_pos_error_deg, f.swing_max_pos_error_deg},
                            {"swing_max_neg_error", a.swing_max_neg_error_deg, f.swing_max_neg_error_deg},
                            {"swing_rms_error", a.swing_rms_error_deg, f.swing_rms_error_deg},
                            {"error_at_14pct", a.error_at_14pct_deg, f.error_at_14pct_deg},
                            {"error_at_62pct", a.error_at_62pct_deg, f.error_at_62pct_deg},
                            {"error_at_77pct", a.error_at_77pct_deg, f.error_at_77pct_deg},
                            {"peak_knee_flexion", a.peak_knee_flexion_deg, f.peak_knee_flexion_deg}})
    EXPECT_NEAR(x, y, d) << name;
  EXPECT_NEAR(a.peak_knee_flexion_pct, f.peak_knee_flexion_pct, 0.5);
  const double dl_mm = maxMomentArm(r) * d * M_PI / 180 * 1e3;
  EXPECT_NEAR(a.damper_length_min_mm, f.damper_length_min_mm, dl_mm);
  EXPECT_NEAR(a.damper_length_max_mm, f.damper_length_max_mm, dl_mm);
  const double T = r.gait.cycle_s;
  EXPECT_NEAR(a.electrical_energy_per_cycle_j, f.electrical_energy_per_cycle_j,
              2 * r.damper.coil_resistance_ohm * r.damper.i_max_a * kMeanCurrentContractA * T);
  EXPECT_NEAR(a.saturated_fraction, f.saturated_fraction, 0.01);
  const int cycles = r.sim.eval_cycles;
  EXPECT_NEAR(a.current_cmd_tv_per_cycle_a, f.current_cmd_tv_per_cycle_a, 2 * sum_dc / cycles + 1e-12);
  EXPECT_NEAR(a.desired_torque_tv_per_cycle_nm, f.desired_torque_tv_per_cycle_nm, 2 * sum_dtau / cycles + 1e-12);
  EXPECT_NEAR(a.peak_damper_force_n, f.peak_damper_force_n, max_df + 1e-12);
  EXPECT_GT(n_eval, 0);
}

void contractCase(b::Scenario s, double step_s = 1e-3) {
  const b::RunResult ref = runWith(s, b::IntegratorKind::RkMerson);
  const b::RunResult fast = runWith(s, b::IntegratorKind::FixedRk2, step_s);
  expectContract(s, ref, fast);
}

}  // namespace

// The closed form is the lag's exact solution: a constant 1 A command from 0 A
// gives i(t) = 1 - exp(-t / tau) at every sample, to rounding, whatever the step.
TEST(FastIntegrator, CoilCurrentIsTheLagsExactSolution) {
  b::Scenario s;
  s.controller.type = "constant";
  s.controller.constant_current_a = 1.0;
  s.damper.initial_current_a = 0.0;
  s.sim.cycles = 1;
  s.sim.eval_cycles = 1;
  const b::RunResult r = runWith(s, b::IntegratorKind::FixedEuler);
  ASSERT_GT(r.rows.size(), 900u);
  for (const b::SampleRow& row : r.rows)
    ASSERT_NEAR(row.current_a, 1.0 - std::exp(-row.time_s / s.damper.tau_s), 1e-12) << row.time_s;
}

// The samples fall where the PeriodicEventHandler under a TimeStepper puts them,
// bit for bit, none at the end.
TEST(FastIntegrator, SamplesAtTheTimesOfTheEventHandler) {
  b::Scenario s;
  s.sim.cycles = 1;
  s.sim.eval_cycles = 1;
  s.controller.rate_hz = 300;  // a period that is not a binary fraction
  const b::RunResult ref = runWith(s, b::IntegratorKind::RkMerson);
  const b::RunResult fast = runWith(s, b::IntegratorKind::FixedRk2);
  ASSERT_EQ(ref.rows.size(), fast.rows.size());
  for (size_t i = 0; i < ref.rows.size(); ++i) EXPECT_EQ(ref.rows[i].time_s, fast.rows[i].time_s);
}

TEST(FastIntegrator, ContractAt1kHz) { contractCase(idealSensor()); }

TEST(FastIntegrator, ContractAt200Hz) {
  b::Scenario s = idealSensor();
  s.controller.rate_hz = 200;
  contractCase(s);
}

TEST(FastIntegrator, ContractAt50Hz) {
  b::Scenario s = idealSensor();
  s.controller.rate_hz = 50;
  contractCase(s);
}

// Bouc-Wen's z has rates up to about 5000 1/s: an explicit step is stable for
// h |lambda| <= 2 (Heun), h <= 0.4 ms, and is accurate at 0.1 ms, where the
// path costs 20 realizations per ms, no fewer than RK-Merson's 18.
TEST(FastIntegrator, ContractWithBoucWenAtTenthMillisecondSteps) {
  b::Scenario s = idealSensor();
  s.damper.model = mrknee::actuators::DamperModel::BoucWen;
  contractCase(s, 1e-4);
}

// The reason the contract runs without the ADC: the 12-bit loop turns a
// microdegree into a tenth of a degree. If this stops holding (a smoother sensor
// model), the contract above should run with the default sensor too.
TEST(FastIntegrator, TwelveBitLoopAmplifiesAMicrodegree) {
  b::Scenario s;
  const b::RunResult ref = runWith(s, b::IntegratorKind::RkMerson);
  s.initial_knee_offset_rad = 1e-6 * M_PI / 180;
  const b::RunResult nudged = runWith(s, b::IntegratorKind::RkMerson);
  EXPECT_GT(maxKneeDeviationDeg(ref, nudged), kKneeContractDeg);
}

// Walking with ideal sensors (knee potentiometer and pylon load cell without
// ADC): RK-Merson at 1e-6 is 0.001 deg from 1e-8 there, so the contract is
// meaningful. The foot's contact and the 5 kN m/rad stop need 0.1 ms sub-steps
// (measured over 4 strides: 8.4 deg at 1 ms, 2.8 at 0.5 ms, 0.074 at 0.25 ms,
// 0.0003 deg at 0.1 ms), 20 realizations per ms against RK-Merson's 9: walking
// gains nothing from the fast path and stays on rk-merson.
TEST(FastIntegrator, ContractWhenWalkingAtTenthMillisecondSteps) {
  b::Scenario s;
  s.mode = mrknee::biomech::Mode::Walk;
  s.sensor.adc_bits = 0;
  s.load_sensor.adc_bits = 0;
  s.sim.cycles = 2;
  s.sim.eval_cycles = 1;
  contractCase(s, 1e-4);
}

// The default, quantised loop (12-bit potentiometer): a pointwise contract cannot
// hold (TwelveBitLoopAmplifiesAMicrodegree), so the metrics are held to the
// reference's own noise floor. The ensemble differs from RK-Merson at 1e-8 only
// below anything physical: RK-Merson at accuracies 1e-6 to 1e-10 and at 1e-8
// started 1e-6 to 1e-3 deg off its reference knee either side (at most 1/90 of
// an ADC step, 360/4096 deg). Each metric's floor is the ensemble's standard
// deviation (or a thousandth of its unit, one sample of a percent or fraction,
// where the ensemble agrees exactly), and the fast path must stay within 3 of
// them of the ensemble mean. Measured (z = |fast - mean| / sd, the worst metric):
// fixed-rk2 1.6 (peak damper force), fixed-rk3/rk4 2.4, fixed-rk2 at 0.5 and
// 0.25 ms 2.7 and 0.8; fixed-euler 7.8 and a coil lag 5 % long (10.5 ms) 39,
// which the floor tells apart (the test below).
namespace {
const b::MetricNoiseFloor& defaultNoiseFloor() {
  static const b::MetricNoiseFloor floor = b::metricNoiseFloor(b::Scenario{});
  return floor;
}
std::pair<double, std::string> worstZ(const b::Metrics& m) {
  const b::MetricZ w = b::worstMetricZ(defaultNoiseFloor(), m);
  return {w.z, w.name};
}
constexpr double kNoiseFloorContractZ = 3.0;
}  // namespace

TEST(FastIntegrator, DefaultSensorMetricsWithinTheReferencesNoiseFloor) {
  for (const b::IntegratorKind integrator : {b::IntegratorKind::FixedRk2, b::IntegratorKind::FixedRk3}) {
    const b::RunResult r = runWith(b::Scenario{}, integrator);
    const auto [z, name] = worstZ(r.metrics);
    EXPECT_LE(z, kNoiseFloorContractZ) << b::integratorName(integrator) << ": " << name;
  }
}

// The floor has teeth: a coil lag 5 % long on the same fast path, or explicit
// Euler's first-order error, is outside it.
TEST(FastIntegrator, NoiseFloorTellsAFivePercentCoilLagApart) {
  b::Scenario s;
  s.damper.tau_s *= 1.05;
  EXPECT_GT(worstZ(runWith(s, b::IntegratorKind::FixedRk2).metrics).first, kNoiseFloorContractZ);
  EXPECT_GT(worstZ(runWith(b::Scenario{}, b::IntegratorKind::FixedEuler).metrics).first, kNoiseFloorContractZ);
}
