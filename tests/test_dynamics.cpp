// Tests of the Simbody knee model against MODEL.md's shank equation, integrated
// here independently of the project's dynamics code, and of energy conservation
// of the undamped shank pendulum.
//
// Used from the project: the scenario's parameter values, gaits::GaitReference
// (the prescribed theta1(t) and its exact derivatives) and actuators::sigmoidForce
// (the value of the damper law). Everything else on the ODE side (mass matrix,
// Coriolis and gravity terms, the linkage geometry, the generalized damper force
// and the integrator) is written out in this file.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "actuators/sigmoid.h"
#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "biomech/scenario.h"
#include "gaits/gaits.h"

namespace b = mrknee::biomech;
namespace g = mrknee::gaits;

namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

// ---------------------------------------------------------------------------
// MODEL.md's shank equation with the hip angle prescribed and the hip fixed:
//
//   M22 theta2'' + M21 theta1'' + C2 + G2 = Q2
//
// derived from the shank's Lagrangian. The shank COM is at
//   P = l1 (sin th1, -cos th1) + r2 (sin th2, -cos th2),
// so T = 1/2 m2 |P'|^2 + 1/2 I2 th2'^2 with
//   |P'|^2 = l1^2 th1'^2 + r2^2 th2'^2 + 2 l1 r2 th1' th2' cos(th1 - th2),
// and V = -m2 g (l1 cos th1 + r2 cos th2). d/dt dT/dth2' - dT/dth2 + dV/dth2 = Q2
// gives
//   M22 = I2 + m2 r2^2                          (I2 about the COM, parallel axis)
//   M21 = m2 l1 r2 cos(th1 - th2)
//   C2  = -m2 l1 r2 sin(th1 - th2) th1'^2       (the th1' th2' terms cancel)
//   G2  = m2 g r2 sin(th2)
// ---------------------------------------------------------------------------
struct ShankOde {
  enum class Coupling {
    kCorrect,  // M21 = m2 l1 r2 cos(th1 - th2), as derived above
    kSeedEq6,  // the seed's eq. (6): M21 = I1 + m1 r1^2 + m2 r2^2 (wrong; for the sensitivity check only)
  };

  // Segments and gravity (SI).
  double m1, r1, I1;      // thigh (only for the seed's wrong coupling)
  double m2, r2, I2, l1;  // shank, and the thigh length (hip E to knee C)
  double g;
  // Prescribed thigh: the gait reference, or held at a fixed angle.
  const g::GaitReference* gait = nullptr;
  double locked_thigh_rad = 0.0;
  bool hip_locked = false;
  // Damper (SI geometry; the law takes mm and mm/s).
  bool damper_enabled = true;
  mrknee::actuators::SigmoidParams law;
  double current_a = 0.0;
  double ref_length_m = 0.0;
  double l_cb = 0.0, l_cd = 0.0, psi0 = 0.0;
  Coupling coupling = Coupling::kCorrect;

  explicit ShankOde(const b::Scenario& s, const g::GaitReference* reference)
      : m1(s.thigh.mass_kg), r1(s.thigh.com_m), I1(s.thigh.inertia_kgm2),
        m2(s.shank.mass_kg), r2(s.shank.com_m), I2(s.shank.inertia_kgm2), l1(s.thigh.length_m),
        g(s.gravity_m_s2), gait(reference), locked_thigh_rad(s.hip.locked_rad), hip_locked(s.hip.motion == b::HipMotionKind::Locked),
        damper_enabled(s.damper.enabled), law(s.damper.law), current_a(s.controller.constant_current_a),
        ref_length_m(s.damper.ref_length_m), l_cb(s.linkage.l_cb_m), l_cd(s.linkage.l_cd_m),
        psi0(s.linkage.psi0_rad) {}

  struct Thigh {
    double th, thd, thdd;
  };
  Thigh thigh(double t) const {
    if (hip_locked) return {locked_thigh_rad, 0.0, 0.0};
    const g::JointReference r = gait->at(t);
    return {r.thigh, r.thigh_d, r.thigh_dd};
  }

  // Q2, the generalized force of the damper on theta2. The damper is a two-force
  // member B-D; by the law of cosines in triangle BCD with psi = phi + psi0,
  //   l^2 = lCD^2 + lCB^2 - 2 lCD lCB cos(psi),  dl/dphi = lCD lCB sin(psi) / l,
  // and it lengthens at l' = dl/dphi phi'. F > 0 resists lengthening, so its
  // virtual work is -F dl = -F dl/dphi dphi, and with phi = th1 - th2
  // (dphi/dth2 = -1) the force on theta2 is Q2 = +F dl/dphi.
  double q2(double phi, double phid) const {
    if (!damper_enabled) return 0.0;
    const double psi = phi + psi0;
    const double l = std::sqrt(l_cd * l_cd + l_cb * l_cb - 2.0 * l_cd * l_cb * std::cos(psi));
    const double dl_dphi = l_cd * l_cb * std::sin(psi) / l;
    const double rate = dl_dphi * phid;
    const double f = mrknee::actuators::sigmoidForce(law, current_a, 1e3 * (l - ref_length_m), 1e3 * rate);
    return f * dl_dphi;
  }

  // theta2'' at time t.
  double accel(double t, double th2, double th2d) const {
    const Thigh h = thigh(t);
    const double m22 = I2 + m2 * r2 * r2;
    const double m21 = coupling == Coupling::kCorrect ? m2 * l1 * r2 * std::cos(h.th - th2)
                                                      : I1 + m1 * r1 * r1 + m2 * r2 * r2;
    const double c2 = -m2 * l1 * r2 * std::sin(h.th - th2) * h.thd * h.thd;
    const double g2 = m2 * g * r2 * std::sin(th2);
    return (q2(h.th - th2, h.thd - th2d) - m21 * h.thdd - c2 - g2) / m22;
  }

  // Classical RK4 on y = (theta2, theta2') from t0 to t1 in equal steps no longer than h_max.
  void integrate(double t0, double t1, double h_max, double& th2, double& th2d) const {
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / h_max - 1e-9)));
    const double h = (t1 - t0) / n;
    for (int i = 0; i < n; ++i) {
      const double t = t0 + i * h;
      const double k1q = th2d, k1u = accel(t, th2, th2d);
      const double k2q = th2d + 0.5 * h * k1u, k2u = accel(t + 0.5 * h, th2 + 0.5 * h * k1q, k2q);
      const double k3q = th2d + 0.5 * h * k2u, k3u = accel(t + 0.5 * h, th2 + 0.5 * h * k2q, k3q);
      const double k4q = th2d + h * k3u, k4u = accel(t + h, th2 + h * k3q, k4q);
      th2 += h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      th2d += h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
    }
  }

  // Knee flexion phi = th1 - th2 (rad) at each of `times` (ascending, from 0),
  // starting where KneeModel::initialState() does: the shank on the reference
  // shank angle and rate at t = 0.
  std::vector<double> kneeAt(const std::vector<double>& times, double h_max) const {
    const g::JointReference r0 = gait->at(0.0);
    double th2 = r0.shank(), th2d = r0.shank_d(), t = 0.0;
    std::vector<double> out;
    out.reserve(times.size());
    for (double ti : times) {
      if (ti > t) integrate(t, ti, h_max, th2, th2d);
      t = std::max(t, ti);
      out.push_back(thigh(t).th - th2);
    }
    return out;
  }
};

double maxAbsDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// A passive scenario: constant current, no knee stops, 2 s of the default gait.
b::Scenario passiveScenario(double current_a, bool damper_enabled) {
  b::Scenario s;
  s.name = "dynamics-test";
  s.sim.cycles = 2;  // 2 s at the 1 s cycle
  s.sim.eval_cycles = 1;
  s.sim.integrator = b::IntegratorKind::RkMerson;  // error-controlled, at the accuracy below (the bench's default is fixed-rk2)
  s.sim.accuracy = 1e-10;
  s.knee_stops.enabled = false;  // not part of MODEL.md's equation
  s.damper.enabled = damper_enabled;
  s.controller.type = "constant";
  s.controller.constant_current_a = current_a;
  s.damper.initial_current_a = current_a;  // the coil current then stays constant
  return s;
}

struct Comparison {
  double max_diff_rad;         // Simbody vs the RK4 solution at h = 5e-5 s
  double step_halving_rad;     // RK4 at h = 1e-4 s vs 5e-5 s (its own error is ~1/15 of this)
  double seed_eq6_diff_rad;    // Simbody vs the ODE with the seed's eq. (6) coupling
};

Comparison compareWithOde(const b::Scenario& s) {
  const b::RunResult res = b::run(s);
  EXPECT_TRUE(res.complete) << res.failure;
  // run() records one row per controller sample, 1 ms apart, up to the last
  // sample before the end (1.999 s).
  EXPECT_GE(res.rows.size(), 1999u);
  EXPECT_GE(res.rows.back().time_s, 2.0 - 1e-3 - 1e-9);
  std::vector<double> times, simbody;
  for (const b::SampleRow& r : res.rows) {
    times.push_back(r.time_s);
    simbody.push_back(r.knee_deg * kRadPerDeg);
  }
  const g::GaitReference reference(g::builtinGait(s.gait.source), b::resolveDefaults(s).gait.cycle_s);
  ShankOde ode(s, &reference);
  const std::vector<double> fine = ode.kneeAt(times, 5e-5);
  const std::vector<double> coarse = ode.kneeAt(times, 1e-4);
  ode.coupling = ShankOde::Coupling::kSeedEq6;
  const std::vector<double> seed = ode.kneeAt(times, 1e-4);
  return {maxAbsDiff(simbody, fine), maxAbsDiff(fine, coarse), maxAbsDiff(simbody, seed)};
}

void checkAgainstOde(const b::Scenario& s) {
  const Comparison c = compareWithOde(s);
  // The reference solution itself is accurate to far below 1e-7 rad.
  EXPECT_LT(c.step_halving_rad, 1e-9);
  EXPECT_LT(c.max_diff_rad, 1e-6);
  // The comparison discriminates: the seed's coupling is off by far more.
  EXPECT_GT(c.seed_eq6_diff_rad, 1e-2);
  std::printf("  knee |Simbody - ODE| max %.3g rad; RK4 step halving %.3g rad; seed eq. (6) ODE off by %.3g rad\n",
              c.max_diff_rad, c.step_halving_rad, c.seed_eq6_diff_rad);
}

}  // namespace

// The knee angle of the Simbody model (biomech::run, RK-Merson at 1e-10) against
// MODEL.md's equation integrated by RK4 here, at every recorded 1 kHz sample over
// 2 s of the default gait (camargo2021-normal, 1 s cycle).
//
// Measured when this test was written (Release, RK-Merson at 1e-10): max
// |Simbody - ODE| = 4.4e-11 rad at 1 A, 2.3e-11 rad at 0 A, 3.8e-11 rad with the
// damper removed; RK4 step halving (1e-4 vs 5e-5 s) differs by at most 2.1e-11 rad.
// Sensitivity: with the seed's eq. (6) coupling, M21 = I1 + m1 r1^2 + m2 r2^2
// (no cos term, the thigh's inertia), the ODE departs from Simbody by 2.1 rad
// (1 A), 2.6 rad (0 A) and 8.8 rad (no damper) within the 2 s, i.e. ten orders of
// magnitude above the tolerance; the asserted comparison uses the correct coupling.
TEST(DynamicsVsIndependentOde, ConstantCurrent1A) { checkAgainstOde(passiveScenario(1.0, true)); }
TEST(DynamicsVsIndependentOde, ConstantCurrent0A) { checkAgainstOde(passiveScenario(0.0, true)); }
TEST(DynamicsVsIndependentOde, DamperRemoved) { checkAgainstOde(passiveScenario(0.0, false)); }

// Thigh locked, damper removed, knee stops off: the shank is a compound
// pendulum on a fixed pin, started at the reference shank angle and rate (a
// non-trivial swing). Kinetic plus gravity potential energy must stay constant.
TEST(DynamicsEnergyConserved, LockedThighUndampedPendulum) {
  b::Scenario s = passiveScenario(0.0, false);
  s.hip.motion = b::HipMotionKind::Locked;
  s.hip.locked_rad = 0.0;
  b::validate(s);
  b::KneeModel model(s);
  const SimTK::MultibodySystem& sys = model.system();

  SimTK::State state = model.initialState();
  sys.realize(state, SimTK::Stage::Velocity);
  const double e0 = sys.calcEnergy(state);
  ASSERT_GT(std::abs(model.kneeFlexion(state)), 5 * kRadPerDeg) << "the shank should start away from equilibrium";

  // The energy of the shank hanging at rest: the swing's energy is e0 - e_rest.
  SimTK::State rest = state;
  model.shank().setOneQ(rest, SimTK::MobilizerQIndex(0), 0.0);
  model.shank().setOneU(rest, SimTK::MobilizerUIndex(0), 0.0);
  sys.realize(rest, SimTK::Stage::Velocity);
  const double swing = e0 - sys.calcEnergy(rest);
  ASSERT_GT(swing, 0.01);

  SimTK::RungeKuttaMersonIntegrator integ(sys);
  integ.setAccuracy(1e-12);
  SimTK::TimeStepper stepper(sys, integ);
  stepper.initialize(state);
  double max_drift = 0.0, min_knee = 1e9, max_knee = -1e9;
  for (int k = 1; k <= 1000; ++k) {  // 10 s, sampled every 10 ms
    stepper.stepTo(0.01 * k);
    const SimTK::State& sk = stepper.getState();
    sys.realize(sk, SimTK::Stage::Velocity);
    max_drift = std::max(max_drift, std::abs(sys.calcEnergy(sk) - e0));
    min_knee = std::min(min_knee, model.kneeFlexion(sk));
    max_knee = std::max(max_knee, model.kneeFlexion(sk));
  }
  EXPECT_NEAR(stepper.getState().getTime(), 10.0, 1e-12);
  // The swing really swings (through the hanging position, both ways).
  EXPECT_LT(min_knee, 0.0);
  EXPECT_GT(max_knee, 0.0);
  // Relative to the total energy (whose zero is the hip's height) and, stricter,
  // to the swing's own energy above the hanging rest.
  EXPECT_LT(max_drift, 1e-8 * std::abs(e0));
  EXPECT_LT(max_drift, 1e-8 * swing);
  std::printf("  energy drift %.3g J over 10 s: %.3g of |E| = %.4g J, %.3g of the swing's %.4g J\n", max_drift,
              max_drift / std::abs(e0), std::abs(e0), max_drift / swing, swing);
}
