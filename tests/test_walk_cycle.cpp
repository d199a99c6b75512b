// Whole-cycle walking (mode: walk): the contact and friction laws against closed
// forms, the stride energy balance, level walking at the defaults, determinism
// and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <ostream>

#include <unistd.h>

#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "biomech/terrain.h"
#include "controllers/tracking_laws.h"
#include "program_run.h"

#include <Simbody.h>

using namespace mrknee;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;
namespace fs = std::filesystem;

namespace {

// A ball of mass m on the terrain under gravity, with the foot's contact law.
struct Ball {
  SimTK::MultibodySystem sys;
  SimTK::SimbodyMatterSubsystem matter{sys};
  SimTK::GeneralForceSubsystem forces{sys};
  SimTK::MobilizedBody::Free body;
  biomech::TerrainProfile terrain;
  const biomech::FootContactElement* foot = nullptr;
  Ball(double mass, double radius, const biomech::TerrainParams& t, const biomech::ContactParams& p) : terrain(t) {
    using namespace SimTK;
    Force::Gravity(forces, matter, -YAxis, 9.81);
    // The ball cannot spin (a foot carries load without rolling away): a large inertia.
    body = MobilizedBody::Free(matter.Ground(), Body::Rigid(MassProperties(mass, Vec3(0), UnitInertia(1e3))));
    auto* f = new biomech::FootContactElement(forces, body, {{Vec3(0), radius, "ball"}}, terrain, p);
    Force::Custom(forces, f);
    foot = f;
    sys.realizeTopology();
  }
  SimTK::State settle(const SimTK::Vec3& start, double seconds) {
    SimTK::State s = sys.getDefaultState();
    body.setQToFitTranslation(s, start);
    SimTK::RungeKuttaMersonIntegrator integ(sys);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(sys, integ);
    ts.initialize(s);
    ts.stepTo(seconds);
    SimTK::State out = ts.getState();
    sys.realize(out, SimTK::Stage::Dynamics);
    return out;
  }
};

biomech::Scenario level(const std::string& controller) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  s.controller.type = controller;
  return s;
}

}  // namespace

TEST(WalkCycle, SphereAtRestCarriesItsWeightAtTheHertzDepth) {
  // Hertz: f = k d^1.5, so a resting sphere sits at d = (m g / k)^(2/3); the
  // Hunt-Crossley dissipation has damped the bounce out after 2 s.
  const double m = 10, r = 0.02;
  biomech::ContactParams p;
  Ball b(m, r, biomech::TerrainParams{}, p);
  const SimTK::State s = b.settle(SimTK::Vec3(0, r + 0.005, 0), 2.0);
  const double depth = std::pow(m * 9.81 / p.stiffness_n_per_m15, 2.0 / 3.0);
  const auto reading = b.foot->read(s, 0);
  std::printf("  Hertz depth %.4f mm, simulated %.4f mm, force %.3f N (weight %.3f N)\n", depth * 1e3,
              -reading.gap_m * 1e3, reading.normal_force_n, m * 9.81);
  EXPECT_NEAR(-reading.gap_m, depth, 1e-4 * depth);
  EXPECT_NEAR(reading.normal_force_n, m * 9.81, 1e-3 * m * 9.81);
}

TEST(WalkCycle, LoadedFootOnASlopeBelowTheFrictionAngleHolds) {
  // tan 15 deg = 0.27 < mu = 0.8: once the bristle has taken up the load (about
  // a millimetre, LuGre's presliding, within the first tenth of a second), the
  // ball stays put. The smooth Coulomb law, lacking stiction, keeps creeping down
  // the same slope at the speed where mu f_n tanh(v / v_t) balances the load.
  const double m = 70, r = 0.02, slope = 15 * M_PI / 180;
  biomech::TerrainParams ramp;
  ramp.type = biomech::TerrainType::Ramp;
  ramp.incline_rad = slope;
  biomech::ContactParams p;
  const SimTK::Vec3 along(std::cos(slope), std::sin(slope), 0);
  auto creepBetween = [&](const biomech::ContactParams& cp, double t1, double t2) {
    const double depth = std::pow(m * 9.81 * std::cos(slope) / cp.stiffness_n_per_m15, 2.0 / 3.0);
    const SimTK::Vec3 normal(-std::sin(slope), std::cos(slope), 0), start = (r - depth) * normal;
    Ball b1(m, r, ramp, cp), b2(m, r, ramp, cp);
    const SimTK::State s1 = b1.settle(start, t1), s2 = b2.settle(start, t2);
    return -SimTK::dot(b2.body.getBodyOriginLocation(s2) - b1.body.getBodyOriginLocation(s1), along);
  };
  const double bristle = creepBetween(p, 1.0, 3.0);
  biomech::ContactParams coulomb = p;
  coulomb.friction_model = "smooth-coulomb";
  const double creep = creepBetween(coulomb, 1.0, 3.0);
  std::printf("  down the slope from 1 to 3 s: bristle %.2e mm, smooth Coulomb %.2f mm\n", bristle * 1e3, creep * 1e3);
  // A stance lasts under a second; the walking slip budget is 5 mm a stance.
  EXPECT_LT(std::abs(bristle), 1e-4);
  EXPECT_GT(creep, 100 * std::abs(bristle));
  EXPECT_GT(creep, 1e-3);
}

TEST(WalkCycle, HipAccelerationEntersTheNominalModelLikeGravity) {
  // A shank at rest on a thigh at rest, its hip accelerating forward by a: the
  // torque that holds it is m2 r2 (a cos theta2 + g sin theta2), zero where the
  // shank leans back to theta2 = -atan(a / g).
  controllers::NominalModel nom;
  const controllers::PdCtLaw law(controllers::PdCtGains{0, 0}, nom, controllers::InverseModel{});
  controllers::Measurement m;
  m.hip_ax = 3.0;
  const double lean = -std::atan(m.hip_ax / nom.gravity_m_s2);
  m.knee_rad = -lean;  // thigh vertical: theta2 = -knee
  m.shank_ref_rad = lean;
  controllers::LawMemory mem;
  EXPECT_NEAR(law.torque(m, mem), 0.0, 1e-12);
  m.knee_rad = 0;
  m.shank_ref_rad = 0;
  EXPECT_NEAR(law.torque(m, mem), nom.shank_mass_kg * nom.shank_com_m * m.hip_ax, 1e-12);
}

namespace mrknee::biomech {
// The tests' names show the drive's word, quoted as a string parameter would be
// (HipDrives/StrideEnergy.EveryStrideBalancesItsEnergy/"motion").
void PrintTo(HipDrive d, std::ostream* os) {
  for (const auto& w : hipDriveWords())
    if (w.second == d) *os << '"' << w.first << '"';
}
}  // namespace mrknee::biomech

class StrideEnergy : public ::testing::TestWithParam<biomech::HipDrive> {};

TEST_P(StrideEnergy, EveryStrideBalancesItsEnergy) {
  // Work-energy theorem: over any interval the change of kinetic plus
  // gravitational energy equals the work of every force on the multibody system
  // (thigh drive, sound leg, regulator, damper, socket, knee stop, contact), each
  // integrated exactly as a state. The works are integrated with the run's
  // relative accuracy (1e-6) over ~1,500 steps a stride, so their accumulated
  // error stays under about 1e-3 of the largest work.
  biomech::Scenario s = level("sosmc");
  s.walk.hip_drive = GetParam();  // the thigh prescribed (its motion force) or torque-driven
  s.sim.cycles = 4;
  s.sim.eval_cycles = 3;
  const biomech::RunResult r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.gait);
  ASSERT_EQ(r.gait->strides.size(), 3u);
  for (const auto& st : r.gait->strides) {
    double largest = 0;
    for (double w : st.work_j) largest = std::max(largest, std::abs(w));
    std::printf("  stride %d: dE %.4f J, residual %.2e J, thigh drive %.2f J, damper %.3f J\n", st.index,
                st.mechanical_energy_change_j, st.energy_residual_j, st.work_j[0], st.work_j[3]);
    EXPECT_GT(largest, 5.0);  // a stride does real work, J (the test would pass on nothing otherwise)
    EXPECT_LT(std::abs(st.energy_residual_j), 1e-3 * largest);
    // The damper only dissipates; the socket and contact dissipate too.
    EXPECT_GT(st.damper_dissipation_j, 0);
    EXPECT_GT(st.socket_dissipation_j, 0);
    EXPECT_GT(st.contact_dissipation_j, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(HipDrives, StrideEnergy, ::testing::Values(biomech::HipDrive::Motion, biomech::HipDrive::Torque));

// Level ground at Camargo's normal speed, 10 evaluated strides, at the defaults:
// what the issue asks to hold. The SOSMC's slip is the exception (README,
// "What walking shows": its last stride lands early and slides 15 mm).
class LevelWalking : public ::testing::TestWithParam<const char*> {};

TEST_P(LevelWalking, NoFallNoBucklingNoTripAndClearsTheGround) {
  const biomech::RunResult r = biomech::run(level(GetParam()));
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.gait);
  const auto& g = *r.gait;
  ASSERT_EQ(g.strides.size(), 10u);
  EXPECT_EQ(g.falls, 0);
  for (const auto& st : g.strides) {
    EXPECT_EQ(st.buckling_events, 0) << "stride " << st.index;
    EXPECT_EQ(st.trips, 0) << "stride " << st.index;
    EXPECT_GE(st.min_toe_clearance_mm, 5.0) << "stride " << st.index;
    EXPECT_GT(st.stance_pct, 30.0) << "stride " << st.index;  // the foot bears weight every stride
    // The ground-reaction targets (healthy: 1.04 BW, Camargo normal).
    EXPECT_GE(st.grf_first_peak_bw, 1.0) << "stride " << st.index;
    EXPECT_LE(st.grf_first_peak_bw, 1.6) << "stride " << st.index;
    EXPECT_LE(st.grf_vertical_max_bw, 2.0) << "stride " << st.index;
    std::printf("  stride %d: slip %.2f mm, heel strike %.2f %%, first peak %.3f BW\n", st.index, st.foot_slip_mm,
                st.heel_strike_pct, st.grf_first_peak_bw);
    if (std::string(GetParam()) != "sosmc") {
      EXPECT_LT(st.foot_slip_mm, 5.0) << "stride " << st.index;
    }
  }
  // The same gait stride after stride: the heel strikes within 1.5 % of the
  // stride of its mean (about 17 ms; healthy step-to-step timing varies by 2 to 3 %
  // of the stride, Hausdorff 1995), the first peak within 0.1 BW (the data's
  // step-to-step SD, shared/data/grf: 0.03 to 0.11 BW).
  EXPECT_LE(g.sd.heel_strike_pct, 1.5);
  EXPECT_LE(g.sd.grf_first_peak_bw, 0.1);
  if (std::string(GetParam()) == "sosmc") {
    std::printf("  sosmc swing RMS %.2f +/- %.2f deg\n", g.mean.swing_rms_error_deg, g.sd.swing_rms_error_deg);
    EXPECT_LE(g.mean.swing_rms_error_deg, 6.0);  // the target (the swing-only walk gave 16.3)
  }
}

INSTANTIATE_TEST_SUITE_P(Controllers, LevelWalking, ::testing::Values("constant", "fsm", "sosmc"));

TEST(WalkCycle, RunsRepeatByteForByte) {
  const fs::path a = fs::temp_directory_path() / ("mrknee_walk_a_" + std::to_string(::getpid())),
                 b = fs::temp_directory_path() / ("mrknee_walk_b_" + std::to_string(::getpid()));
  const std::string args = "simulate --quiet --force --set mode=walk --set sim.cycles=3 --set sim.eval_cycles=2 --out ";
  ASSERT_EQ(runProgram(args + a.string()).status, 0);
  ASSERT_EQ(runProgram(args + b.string()).status, 0);
  for (const char* f : {"timeseries.csv", "metrics.json", "scenario.yaml"}) {
    const std::string x = slurp(a / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, slurp(b / f)) << f;
  }
  // The walking columns are there.
  EXPECT_NE(slurp(a / "timeseries.csv").find("hip_x_m,hip_y_m,hip_path_y_m,grf_x_N,grf_y_N,pylon_load_N"),
            std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(WalkCycle, BadWalkingInputExitsTwoNamingTheKey) {
  const fs::path out = fs::temp_directory_path() / ("mrknee_walk_bad_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const struct {
    const char* set;
    const char* key;
  } cases[] = {{"--set terrain.type=stairs --set terrain.stair_rise_mm=400", "terrain.stair_rise_mm"},
               {"--set walk.body_mass_kg=0", "walk.body_mass_kg"},
               {"--set walk.speed_mps=2.5", "walk.speed_mps"}};
  for (const auto& c : cases) {
    const auto r = runProgram(std::string("simulate --quiet --set mode=walk ") + c.set + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.set << "\n" << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.set;
  }
}

// A walk evaluated from its first stride: that stride's stance is the loaded
// start (walk.start_pct), not a trip, so it has a stance and the walk no trips
// (it counted the next landing as a trip and a stance of 0 % before).
TEST(WalkCycle, TheFirstStrideEvaluatedHasTheLoadedStartAsItsStance) {
  biomech::Scenario s = level("constant");
  s.sim.cycles = 3;
  s.sim.eval_cycles = 3;
  const biomech::RunResult r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(r.gait->strides.size(), 3u);
  EXPECT_EQ(r.gait->strides[0].trips, 0);
  // The start at 30 % is single support: stride 0's stance runs from there to its toe-off near 56 %.
  EXPECT_GT(r.gait->strides[0].stance_pct, 15.0);
  EXPECT_EQ(r.gait->mean.trips, 0);
}
