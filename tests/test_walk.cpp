// Swing replays over terrain (mode: swing): clearance, trips and heel strike.
#include <gtest/gtest.h>

#include <cmath>

#include "biomech/run.h"
#include "biomech/terrain.h"

#include <Simbody.h>

using namespace mrknee;

namespace {
// Level walking with the ideal actuator: the knee follows the healthy reference,
// so what the foot does is the geometry's (rigid ankle, the hip path model).
biomech::Scenario walking() {
  biomech::Scenario s;
  s.mode = biomech::Mode::Swing;
  s.gait.cycle_s = 1.0;  // the timings below are in seconds of a 1 s cycle
  s.controller.type = "pd-ct";
  s.controller.actuator = biomech::Actuator::IdealTorque;
  s.sim.cycles = 2;
  return s;
}
}  // namespace

TEST(Walk, TerrainProfileHeights) {
  biomech::TerrainParams p;
  p.type = biomech::TerrainType::Stairs;
  p.feature_x_m = 1.0;
  const biomech::TerrainProfile stairs(p);
  EXPECT_DOUBLE_EQ(stairs.height(0.5), 0.0);
  EXPECT_DOUBLE_EQ(stairs.height(1.0 + 0.5 * p.stair_run_m), p.stair_rise_m);
  EXPECT_DOUBLE_EQ(stairs.height(1.0 + 10 * p.stair_run_m), p.stair_count * p.stair_rise_m);
  p.type = biomech::TerrainType::Ramp;
  p.incline_rad = 0.1;
  EXPECT_NEAR(biomech::TerrainProfile(p).height(2.0), 2.0 * std::tan(0.1), 1e-12);
  // A circle's nearest point on a step's edge is the corner.
  const auto n = stairs.nearest({0.95, 0.2});
  EXPECT_NEAR(n.point[0], 1.0, 1e-12);
  EXPECT_NEAR(n.point[1], p.stair_rise_m, 1e-12);
}

TEST(Walk, LevelWalkingClearsTheGroundWithoutTrips) {
  const auto r = biomech::run(walking());
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.walk.has_value());
  const auto& w = *r.walk;
  std::printf("  level: min toe clearance %.1f mm at %.0f %%, heel %.1f mm; heel strike at %.3f s, knee %.0f deg/s, "
              "peak force %.0f N\n",
              w.min_toe_clearance_mm, w.min_toe_clearance_pct, w.min_heel_clearance_mm, w.heel_strike_time_s,
              w.heel_strike_knee_velocity_deg_s, w.peak_contact_force_n);
  EXPECT_TRUE(w.trips.empty());
  EXPECT_GT(w.min_toe_clearance_mm, 0.0);
  EXPECT_TRUE(w.heel_struck);
  // The hip height puts the reference heel on the ground at 100 %: contact within
  // the heel-strike window (3 % of the cycle) of the second stride's end.
  EXPECT_NEAR(w.heel_strike_time_s, 2.0, 0.03 + 1e-3);
  EXPECT_GT(w.peak_contact_force_n, 1.0);
}

TEST(Walk, ObstacleTallerThanTheClearanceTrips) {
  const auto level = biomech::run(walking());
  ASSERT_TRUE(level.complete && level.walk);
  const double clearance = std::min(level.walk->min_toe_clearance_mm, level.walk->min_heel_clearance_mm) * 1e-3;
  const double x = level.walk->min_toe_clearance_x_m;
  auto s = walking();
  s.terrain.type = biomech::TerrainType::Obstacle;
  s.terrain.obstacle_length_m = 0.04;
  s.terrain.feature_x_m = x - 0.02;  // centred under the toe's lowest pass
  s.terrain.obstacle_height_m = clearance + 0.01;
  const auto tall = biomech::run(s);
  ASSERT_TRUE(tall.complete) << tall.failure;
  ASSERT_FALSE(tall.walk->trips.empty());
  const auto& trip = tall.walk->trips.front();
  std::printf("  obstacle %.1f mm at x = %.3f m: trip of the %s at x = %.3f m, %.0f %%\n", 1e3 * s.terrain.obstacle_height_m,
              x, trip.where.c_str(), trip.x_m, trip.gait_percent);
  // Where the sphere touches: its centre lies within a radius (and the 1 kHz
  // sampling's travel) of the obstacle's faces.
  EXPECT_NEAR(trip.x_m, x, 0.02 + s.foot.radius_m + 0.01);
  s.terrain.obstacle_height_m = std::max(0.0, clearance - 0.005);
  const auto low = biomech::run(s);
  ASSERT_TRUE(low.complete) << low.failure;
  EXPECT_TRUE(low.walk->trips.empty()) << "at x = " << low.walk->trips.front().x_m;
}

TEST(Walk, OnARampTheHeelStrikesAtTheSlopesHeight) {
  auto s = walking();
  s.terrain.type = biomech::TerrainType::Ramp;
  s.terrain.incline_rad = 5 * M_PI / 180;
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.walk && r.walk->heel_struck);
  const auto& w = *r.walk;
  const double slope_y = w.heel_strike_x_m * std::tan(s.terrain.incline_rad);
  std::printf("  ramp 5 deg: heel strike at x = %.3f m, heel centre %.4f m, slope surface + radius %.4f m\n",
              w.heel_strike_x_m, w.heel_strike_heel_y_m, slope_y + s.foot.radius_m);
  EXPECT_GT(w.heel_strike_x_m, 1.5);  // the second stride, well up the ramp
  EXPECT_GT(slope_y, 0.1);
  // First contact: the sphere touches the inclined surface, so its centre sits a
  // radius above the slope (less the 1 kHz sample's penetration, under 2 mm).
  EXPECT_NEAR(w.heel_strike_heel_y_m - s.foot.radius_m, slope_y, 2e-3);
  EXPECT_TRUE(w.trips.empty());
}

TEST(Walk, FootContactIsSimbodysHuntCrossleyLaw) {
  // Simbody's compliant contact (CompliantContactSubsystem's Hertz force with
  // Hunt-Crossley dissipation, the law of HuntCrossleyForce) for a sphere of
  // radius r on a half-space, both of plane-strain modulus E and dissipation c:
  // R = r, E_eff = E / 2^1.5, k = (4/3) sqrt(R) E_eff, f = k x^1.5 (1 + 1.5 c x').
  // The foot's element with that k must give the same normal force.
  using namespace SimTK;
  const double r = 0.02, E = 3e6, c = 0.8, depth = 0.0015, rate = 0.3;  // m, Pa, s/m, m, m/s
  MultibodySystem sys;
  SimbodyMatterSubsystem matter(sys);
  GeneralForceSubsystem forces(sys);
  ContactTrackerSubsystem tracker(sys);
  CompliantContactSubsystem contact(sys, tracker);
  // Simbody's half-space occupies x > 0 of its frame: turn it so the ground is y < 0.
  matter.Ground().updBody().addContactSurface(Transform(Rotation(-Pi / 2, ZAxis)),
                                              ContactSurface(ContactGeometry::HalfSpace(), ContactMaterial(E, c, 0, 0, 0)));
  Body::Rigid ball(MassProperties(1.0, Vec3(0), UnitInertia(1)));
  ball.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(r), ContactMaterial(E, c, 0, 0, 0)));
  MobilizedBody::Free body(matter.Ground(), ball);
  biomech::TerrainParams level;
  const biomech::TerrainProfile terrain(level);
  biomech::ContactParams p;
  p.stiffness_n_per_m15 = 4.0 / 3.0 * std::sqrt(r) * E / std::pow(2.0, 1.5);
  p.dissipation_s_per_m = c;
  p.friction = 0;
  auto* foot = new biomech::FootContactElement(forces, body, {{Vec3(0), r, "ball"}}, terrain, p);
  Force::Custom(forces, foot);
  sys.realizeTopology();
  State s = sys.getDefaultState();
  body.setQToFitTranslation(s, Vec3(0, r - depth, 0));
  body.setUToFitLinearVelocity(s, Vec3(0, -rate, 0));
  sys.realize(s, Stage::Dynamics);
  ASSERT_EQ(contact.getNumContactForces(s), 1);
  const double simbody = std::abs(contact.getContactForce(s, 0).getForceOnSurface2()[1][1]);
  const double ours = foot->read(s, 0).normal_force_n;
  std::printf("  sphere %.1f mm deep at %.1f m/s: Simbody compliant contact %.3f N, foot contact %.3f N\n", depth * 1e3,
              rate, simbody, ours);
  EXPECT_NEAR(ours, simbody, 1e-9 * simbody);
}
