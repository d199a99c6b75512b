// The virtual sound leg of the walking rig (biomech/gait_rig.h): where its foot
// lands at each heel strike, and that it only pushes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "biomech/grf_data.h"
#include "biomech/knee_model.h"
#include "walk_scenarios.h"

#include <Simbody.h>

using namespace mrknee;

using mrknee::testing::libraryWalk;

// The foot goes where a body walking on at the nominal speed will be over it at
// mid-stance: (1/2) v T sf ahead of the hip at the heel strike. With the phase
// taken as u - floor(u) of a float time, about one stride time in three put some
// foot (1 - sf/2) v T *behind* the hip within 50 strides (docs/GAIT_RIG.md).
TEST(SoundLeg, EveryFootLandsHalfAStanceAheadOfTheHipAtEverySpeed) {
  int checked = 0;
  for (int cm = 80; cm <= 180; ++cm) {
    const double v = cm / 100.0;
    biomech::KneeModel model(libraryWalk(v));
    const biomech::Scenario& sc = model.scenario();
    const double T = sc.gait.cycle_s, sf = biomech::measuredStanceFraction(sc.walk.speed_mps);
    const double ahead = 0.5 * sc.walk.speed_mps * T * sf;
    SimTK::State s = model.initialState(sc.walk.start_pct / 100.0 * T);
    const biomech::SoundLegStepper& stepper = *model.soundLegStepper();
    const biomech::SoundLegElement& leg = *model.soundLeg();
    for (int k = 0; k < 50; ++k) {
      const double t = stepper.getNextEventTime(s, false);
      ASSERT_GT(t, s.getTime());
      s.setTime(t);
      model.system().realize(s, SimTK::Stage::Position);
      bool terminate = false;
      stepper.handleEvent(s, 0.0, terminate);
      ASSERT_DOUBLE_EQ(leg.phase(s), 0.0) << "speed " << v << " stride " << k;
      const double x = leg.footAnchor(s)[0] - model.hipLocation(s)[0];
      ASSERT_NEAR(x, ahead, 1e-3) << "speed " << v << " m/s, heel strike " << k << " at t = " << t << " s";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 101 * 50);
}

// A leg pushes the body away from its foot and holds only what friction holds:
// whatever the body's state, the force along the leg is >= 0 and the part along
// the ground is at most mu times the part into it.
TEST(SoundLeg, NeverPullsAndStaysInsideTheFrictionCone) {
  biomech::Scenario sc = libraryWalk(1.16);
  sc.terrain.type = biomech::TerrainType::Ramp;
  sc.terrain.incline_rad = 7.5 * M_PI / 180;  // a slope, so the cone is not the vertical's
  biomech::KneeModel model(sc);
  const biomech::Scenario& r = model.scenario();
  const double T = r.gait.cycle_s, mu = r.contact.friction;
  const biomech::SoundLegElement& leg = *model.soundLeg();
  SimTK::State s = model.initialState(r.walk.start_pct / 100.0 * T);
  bool terminate = false;
  model.soundLegStepper()->handleEvent(s, 0.0, terminate);  // a stance of its own
  const double t_hs = leg.heelStrikeTime(leg.strideIndex(s));
  const SimTK::Vec2 foot = leg.footAnchor(s);
  const SimTK::Vec3 n = SimTK::Vec3(-std::tan(r.terrain.incline_rad), 1, 0).normalize();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 4000; ++i) {
    s.setTime(t_hs + (0.5 + 0.45 * u(rng)) * biomech::measuredStanceFraction(r.walk.speed_mps) * T);
    // The body anywhere from 0.5 to 1.3 m from the foot, moving at up to 3 m/s.
    const SimTK::Vec3 p(foot[0] + 0.6 * u(rng), foot[1] + 0.9 + 0.4 * u(rng), 0);
    model.body().setQToFitTranslation(s, p);
    model.body().setUToFitLinearVelocity(s, SimTK::Vec3(3 * u(rng), 3 * u(rng), 0));
    model.system().realize(s, SimTK::Stage::Velocity);
    const SimTK::Vec3 f = leg.force(s);
    const SimTK::Vec3 along = (p - SimTK::Vec3(foot[0], foot[1], 0)).normalize();
    const double fn = SimTK::dot(f, n), ft = std::abs(f[0] * n[1] - f[1] * n[0]);
    ASSERT_GE(SimTK::dot(f, along), -1e-9 * (1 + f.norm())) << "pulls at sample " << i;
    ASSERT_GE(fn, -1e-9);
    ASSERT_LE(ft, mu * fn + 1e-9 * (1 + f.norm())) << "outside the cone at sample " << i;
  }
}
