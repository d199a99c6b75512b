// Test 4: damper length and moment arm from the Simbody stations against the
// closed form (seed eq. 3 and 11, MODEL.md).
#include <gtest/gtest.h>

#include <cmath>

#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "geometry/geometry.h"

using namespace mrknee;

namespace {
// Sets the knee flexion and a flexion rate of 1 rad/s with the thigh locked, so
// that the damper's lengthening rate equals the moment arm dl/dphi.
actuators::DamperReading readAt(const biomech::KneeModel& m, double phi) {
  SimTK::State s = m.system().getDefaultState();
  m.shank().setOneQ(s, SimTK::MobilizerQIndex(0), -phi);
  m.shank().setOneU(s, SimTK::MobilizerUIndex(0), -1.0);
  m.system().realize(s, SimTK::Stage::Time);
  m.system().prescribeQ(s);
  m.system().realize(s, SimTK::Stage::Position);
  m.system().prescribeU(s);
  m.system().realize(s, SimTK::Stage::Velocity);
  return m.damper().read(s);
}

biomech::Scenario lockedThigh(double thigh_deg) {
  biomech::Scenario sc;
  sc.hip.motion = biomech::HipMotionKind::Locked;
  sc.hip.locked_rad = thigh_deg * M_PI / 180;
  return sc;
}
}  // namespace

TEST(Geometry, SimbodyStationsMatchTheCosineLaw) {
  for (double psi0_deg : {0.0, 7.5, -10.0}) {
    biomech::Scenario sc = lockedThigh(17.0);  // the thigh's angle must not matter
    sc.linkage.psi0_rad = psi0_deg * M_PI / 180;
    const biomech::KneeModel model(sc);
    for (double phi_deg = 0; phi_deg <= 120; phi_deg += 2.5) {
      const double phi = phi_deg * M_PI / 180;
      const auto r = readAt(model, phi);
      EXPECT_NEAR(r.length_m, geometry::damperLengthCosineLaw(sc.linkage, phi), 1e-9) << phi_deg;
      if (phi_deg + psi0_deg != 0) {  // the toggle: the arm's sign flips there
        EXPECT_NEAR(r.velocity_m_s, geometry::momentArmCosineLaw(sc.linkage, phi), 1e-9) << phi_deg;
      }
    }
  }
}

TEST(Geometry, GeneralStationsMatchTheirClosedForm) {
  // A variant with B and D off the segment axes.
  biomech::Scenario sc = lockedThigh(-5.0);
  sc.linkage.use_stations = true;
  sc.linkage.b_thigh_m = geometry::Vec2(0.030, -0.020);
  sc.linkage.d_shank_m = geometry::Vec2(-0.025, -0.230);
  const biomech::KneeModel model(sc);
  const auto st = geometry::stationsOf(sc.linkage);
  for (double phi_deg = -5; phi_deg <= 120; phi_deg += 5) {
    const double phi = phi_deg * M_PI / 180;
    const auto r = readAt(model, phi);
    const auto k = geometry::damperKinematics(st, phi);
    EXPECT_NEAR(r.length_m, k.length_m, 1e-9);
    EXPECT_NEAR(r.velocity_m_s, k.moment_arm_m, 1e-9);
    // Finite-difference check of the closed-form arm itself.
    const double h = 1e-6;
    const double fd = (geometry::damperKinematics(st, phi + h).length_m - geometry::damperKinematics(st, phi - h).length_m) / (2 * h);
    EXPECT_NEAR(k.moment_arm_m, fd, 1e-9);
  }
}

TEST(Geometry, MomentArmVanishesAtFullExtension) {
  // MODEL.md: about 3 mm at psi = 3 deg against 42 mm at 60 deg.
  const geometry::LinkageParams p;
  EXPECT_NEAR(geometry::momentArmCosineLaw(p, 3 * M_PI / 180) * 1e3, 3.0, 0.15);
  EXPECT_NEAR(geometry::momentArmCosineLaw(p, 60 * M_PI / 180) * 1e3, 42.0, 0.5);
  EXPECT_NEAR(geometry::damperLengthCosineLaw(p, 0), 0.195, 1e-12);  // lCD - lCB
}

TEST(Geometry, DefaultRunDamperRangeBesideTheSeeds) {
  // Seed section 2.1: 193.7 mm (100 %) to 227 mm (72 %). With psi0 = 0 nothing
  // shorter than lCD - lCB = 195 mm exists (MODEL.md); the longest follows the
  // reference's peak flexion (Camargo 66 deg against the seed's ~64 deg).
  biomech::Scenario sc;
  sc.sim.cycles = 2;
  const auto r = biomech::run(sc);
  ASSERT_TRUE(r.complete) << r.failure;
  std::printf("  damper length over the last cycle: %.1f to %.1f mm (seed: 193.7 to 227)\n",
              r.metrics.damper_length_min_mm, r.metrics.damper_length_max_mm);
  EXPECT_GE(r.metrics.damper_length_min_mm, 195.0 - 1e-6);
  EXPECT_LT(r.metrics.damper_length_min_mm, 197.0);
  EXPECT_NEAR(r.metrics.damper_length_max_mm, 227.0, 4.0);
}
