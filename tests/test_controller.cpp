// The SOSMC law (seed eq. 16-19) and the sensor, without Simbody; the sampled controller's wiring.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/tracking_laws.h"
#include "controllers/sampled_controller.h"
#include "controllers/sensor.h"

using namespace mrknee::controllers;

TEST(Sosmc, OnTheReferenceTheTorqueIsTheInverseDynamics) {
  // e = e' = 0: S = 0, sgn(S) = 0 and the integral stays 0, so eq. 16 reduces
  // to M21 theta1'' + M22 theta2d'' + C2 + G2 of MODEL.md.
  const NominalModel nom;
  const SosmcLaw law({20, 2, 0.5, 0.2}, nom);
  Measurement m;
  m.dt_s = 1e-3;
  m.thigh_rad = 0.3, m.thigh_d = -1.2, m.thigh_dd = 4.0;
  m.knee_rad = 0.5, m.knee_d = 2.0;
  m.shank_ref_rad = m.shank_rad(), m.shank_ref_d = m.shank_d(), m.shank_ref_dd = -7.0;
  LawMemory mem;
  const double th2 = 0.3 - 0.5;
  const double m2 = 2.36, r2 = 0.165, l1 = 0.46;
  const double expected = m2 * l1 * r2 * std::cos(0.5) * 4.0 + (0.078 + m2 * r2 * r2) * -7.0 -
                          m2 * l1 * r2 * std::sin(0.5) * 1.44 + m2 * 9.81 * r2 * std::sin(th2);
  EXPECT_NEAR(law.torque(m, mem), expected, 1e-12);
  EXPECT_EQ(mem.sgn_integral_s, 0.0);
}

TEST(Sosmc, SwitchingTermsPushTheShankTowardTheReference) {
  // Shank behind its reference (e > 0): the torque must exceed the on-reference
  // torque by eps M22 + mu2 sqrt(S) + mu1 dt, the terms of eq. 17 and 19.
  const NominalModel nom;
  const SosmcGains g{20, 2, 0.5, 0.2};
  const SosmcLaw law(g, nom);
  Measurement m;
  m.dt_s = 1e-3;
  m.knee_rad = 0.4;
  m.shank_ref_rad = m.shank_rad() + 0.01;
  LawMemory mem0, mem1;
  Measurement on = m;
  on.shank_ref_rad = on.shank_rad();
  const double base = law.torque(on, mem0);
  const double t = law.torque(m, mem1);
  const double m22 = 0.078 + 2.36 * 0.165 * 0.165, s = 20 * 0.01;
  // The nominal G2 is evaluated at the measured shank angle in both, so the
  // difference is the switching terms alone.
  EXPECT_NEAR(t - base, g.eps_rad_s2 * m22 + g.mu2_nm * std::sqrt(s) + g.mu1_nm_per_s * 1e-3, 1e-12);
  EXPECT_NEAR(mem1.sgn_integral_s, 1e-3, 1e-15);
}

TEST(Sensor, QuantisationIsWithinHalfAnLsb) {
  const SensorParams p;  // 12 bits over one turn
  const double lsb = 2 * M_PI / 4096;
  for (double a = -1.0; a < 2.0; a += 0.001234) EXPECT_LE(std::abs(quantise(p, a) - a), lsb / 2 + 1e-15);
}

TEST(Sensor, FilteredRateOfARampConvergesToItsSlope) {
  // A first-order filter of a constant rate has no steady-state error; after ten
  // time constants (3.2 ms each at 50 Hz) the residue is the quantisation noise.
  SensorParams p;
  p.adc_bits = 0;
  SensorMemory mem;
  KneeReading r{};
  for (int k = 0; k <= 100; ++k) r = senseKnee(p, mem, 0.2 + 1.5 * k * 1e-3, 1e-3);
  EXPECT_NEAR(r.rate_rad_s, 1.5, 1.5 * std::exp(-10.0));
}

TEST(LagCompensation, LeadCancelsTheCoilLagOnARamp) {
  // A first-order lag follows a ramp r t with the steady error r tau; the lead
  // command I + tau dI/dt removes it up to the zero-order hold's own T/2 delay.
  const double tau = 0.010, T = 1e-3, ramp = 10.0;  // A/s, stays below Imax = 2 A
  double plain = 0, compensated = 0, last_wanted = 0;
  double err_plain = 0, err_comp = 0;
  for (int k = 1; k <= 150; ++k) {
    const double wanted = ramp * k * T;
    const double cmd = leadCompensate(wanted, last_wanted, tau, T, 2.0);
    last_wanted = wanted;
    const double decay = std::exp(-T / tau);  // exact lag over one held sample
    plain = wanted + (plain - wanted) * decay;
    compensated = cmd + (compensated - cmd) * decay;
    if (k > 100) {  // after ten time constants
      err_plain = std::abs(ramp * (k + 1) * T - plain);
      err_comp = std::abs(ramp * (k + 1) * T - compensated);
    }
  }
  EXPECT_NEAR(err_plain, ramp * tau, 1.5 * ramp * T);  // r tau, give or take the hold
  EXPECT_LT(err_comp, ramp * T);                                        // within one sample of ramp
  EXPECT_EQ(leadCompensate(1.9, 1.0, tau, T, 2.0), 2.0);                // clamped to Imax
  EXPECT_EQ(leadCompensate(0.1, 1.0, tau, T, 2.0), 0.0);                // and to 0
}

// The controller's wiring is set field by field, by name (sampled_controller.h):
// a required part left unset is refused with its name when the controller is
// made, instead of a null dereference at the first sample of a run.
TEST(SampledControllerParts, ARequiredPartLeftUnsetIsRefusedByName) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::MobilizedBody::Pin shank(matter.Ground(), SimTK::Transform(),
                                        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
                                        SimTK::Transform());
  const ControllerMemoryElement memory(forces);
  const PdLaw law(PdGains{30, 1}, NominalModel{});
  const mrknee::gaits::GaitReference reference(mrknee::gaits::GaitCurves{}, 1.0);
  struct NoActuator : ActuatorPort {
    void hold(SimTK::State&, const ControlOutput&) const override {}
  } actuator;
  SampledControllerParts p;
  auto refusal = [&p]() -> std::string {
    try {
      const SampledController controller(p);
      return "";
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
  };
  EXPECT_EQ(refusal(), "SampledControllerParts: period_s is not set");
  p.period_s = 1e-3;
  EXPECT_EQ(refusal(), "SampledControllerParts: law is not set");
  p.law = &law;
  EXPECT_EQ(refusal(), "SampledControllerParts: reference is not set");
  p.reference = &reference;
  EXPECT_EQ(refusal(), "SampledControllerParts: thigh_truth is not set");
  p.thigh_truth = [](SimTK::State&) { return mrknee::gaits::FourierSeries::Eval{}; };
  EXPECT_EQ(refusal(), "SampledControllerParts: actuator is not set");
  p.actuator = &actuator;
  EXPECT_EQ(refusal(), "SampledControllerParts: memory is not set");
  p.memory = &memory;
  EXPECT_EQ(refusal(), "SampledControllerParts: shank is not set");
  p.shank = shank;
  EXPECT_EQ(refusal(), "");  // the optional parts (observer, walking's sensing, the clock) may stay unset
}
