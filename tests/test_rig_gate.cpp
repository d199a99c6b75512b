// The walking rig's control experiment (issue 21): the rig's control knee
// (impedance-ct on the ideal actuator), its work in the energy ledger, and the
// path referenced to the terrain under the hip.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "biomech/hip_path.h"
#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "controllers/tracking_laws.h"
#include "walk_scenarios.h"

using namespace mrknee;

namespace {

biomech::Scenario idealKneeWalk(double speed_mps) {
  biomech::Scenario s = mrknee::testing::libraryWalk(speed_mps);
  s.controller.type = "impedance-ct";
  s.controller.actuator = biomech::Actuator::IdealTorque;
  return s;
}

}  // namespace

// Stance: tau = K (knee - rest) + D knee' (flexion resisted), the rest angle
// starting where the knee landed and relaxing to full extension at the law's
// rate; from the release on, and in swing, the computed-torque PD, whose value
// is PdCtLaw's with the same gains.
TEST(ImpedanceCt, StiffInLoadedStanceComputedTorqueFromTheReleaseAndInSwing) {
  const controllers::NominalModel nominal;
  const double relax = 0.5;  // rad/s: the 0.1 rad landing is straightened in 0.2 s
  const controllers::ImpedanceCtGains g{400, 40, 1000, 25, 0.10, 0.05, 50, relax};
  const controllers::ImpedanceCtLaw law(g, nominal);
  const controllers::PdCtLaw ct(controllers::PdCtGains{400, 40}, nominal);
  controllers::Measurement m;
  m.has_load = true;
  m.body_weight_n = 760;
  m.pylon_axial_n = 0.5 * 760;
  m.gait_percent = 20;
  m.knee_rad = 0.1, m.knee_d = 0.5;
  m.thigh_rad = 0.2, m.shank_ref_rad = 0.15, m.shank_ref_d = 0.3, m.shank_ref_dd = -1;
  m.dt_s = 0.01;
  controllers::LawMemory mem;
  // Landed at 0.1 rad: after one sample the rest angle is 0.1 - 0.5 * 0.01.
  EXPECT_NEAR(law.torque(m, mem), 1000 * (relax * 0.01) + 25 * 0.5, 1e-9);
  for (int i = 0; i < 25; ++i) law.torque(m, mem);  // 0.26 s: past the 0.2 s to full extension
  EXPECT_NEAR(law.torque(m, mem), 1000 * 0.1 + 25 * 0.5, 1e-9);
  controllers::LawMemory ct_mem;
  const double ct_torque = ct.torque(m, ct_mem);
  m.gait_percent = 55;  // past the rig's thigh release: the loaded knee may flex
  EXPECT_DOUBLE_EQ(law.torque(m, mem), ct_torque);
  // Unloaded (below 0.05 BW) in swing: computed torque, and the state is swing.
  m.gait_percent = 20;
  m.pylon_axial_n = 0.04 * 760;
  EXPECT_DOUBLE_EQ(law.torque(m, mem), ct_torque);
  // Between the thresholds the state holds (hysteresis): still swing at 0.08 BW.
  m.pylon_axial_n = 0.08 * 760;
  EXPECT_DOUBLE_EQ(law.torque(m, mem), ct_torque);
  // Loaded again: a new landing at 0.1 rad, with its own rest angle.
  m.pylon_axial_n = 0.12 * 760;
  EXPECT_NEAR(law.torque(m, mem), 1000 * (relax * 0.01) + 25 * 0.5, 1e-9);
}

// The ideal actuator adds energy where the damper cannot; its work is a channel
// of its own, so the strides still balance (before it was in the ledger the
// residual was -150 to -350 J a stride with this knee).
TEST(RigGate, TheIdealKneesWorkIsInTheLedger) {
  biomech::Scenario s = idealKneeWalk(1.16);
  s.sim.cycles = 4;
  s.sim.eval_cycles = 3;
  const biomech::RunResult r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(r.gait->strides.size(), 3u);
  for (const auto& st : r.gait->strides) {
    const double largest = mrknee::testing::largestWork(st);
    const double knee = st.work_j[static_cast<int>(biomech::WorkChannel::KneeActuator)];
    std::printf("  stride %d: knee actuator %.2f J, residual %.2e J (largest work %.1f J)\n", st.index, knee,
                st.energy_residual_j, largest);
    // The channel matters: its work is above the balance's tolerance, so a ledger
    // without it would not balance.
    EXPECT_GT(std::abs(knee), 2e-3 * largest);
    EXPECT_LT(std::abs(st.energy_residual_j), 1e-3 * largest);  // as StrideEnergy: the run's 1e-6 accuracy
  }
}

// The control experiment of the speed sweep: with the phase from the sound leg's
// event counter, the ideal knee walks the speeds at which the float phase put a
// sound foot behind the body (0.87 m/s fell at stride 6 and 1.10 at stride 3, at
// 5.9 to 7.0 body weights: issue 21).
TEST(RigGate, TheIdealKneeWalksTheSpeedsTheFloatPhaseFelled) {
  for (double v : {0.87, 1.10}) {
    const biomech::RunResult r = biomech::run(idealKneeWalk(v));
    ASSERT_TRUE(r.complete) << v << " m/s: " << r.failure;
    ASSERT_TRUE(r.gait);
    EXPECT_EQ(r.gait->falls, 0) << v;
    EXPECT_EQ(r.gait->mean.buckling_events, 0) << v;
    double largest = 0;
    for (const auto& st : r.gait->strides) largest = std::max(largest, st.grf_vertical_max_bw);
    std::printf("  %.2f m/s: largest vertical reaction %.2f BW\n", v, largest);
    EXPECT_LT(largest, 2.0) << v;  // the bound for the rig gate
  }
}

// The path's height over the terrain under a hip at x is the clock's path when x
// is the clock's v t (bit for bit), and follows the ramp under the actual x.
TEST(RigGate, ThePathIsReferencedToTheTerrainUnderTheHip) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  s.terrain.type = biomech::TerrainType::Ramp;
  s.terrain.incline_rad = 5 * M_PI / 180;
  s.gait.cycle_s = 1.1;  // the excursion's period (resolved from the gait in a run)
  const biomech::HipPath path(s, 1.2, 0.9);
  for (double t : {0.0, 0.37, 1.91, 7.3}) {
    const biomech::PathPoint a = path.at(t), b = path.over(1.2 * t, 1.2, t);
    EXPECT_EQ(a.y, b.y);
    EXPECT_EQ(a.y_d, b.y_d);
    EXPECT_EQ(a.y_dd, b.y_dd);
    // A hip 0.5 m behind the clock: the ramp 0.5 tan(5 deg) lower under it.
    const biomech::PathPoint c = path.over(1.2 * t - 0.5, 1.2, t);
    EXPECT_NEAR(a.y - c.y, 0.5 * std::tan(s.terrain.incline_rad), 1e-12);
  }
}

// The state-driven person (walk.person: state) with the rig's control knee, at
// Camargo's normal speed: the gate's targets that it meets. It walks without a
// fall, trip or buckling, its strides repeat (stride-time SD at most 2 % of the
// stride: the gate's bound), and the regulator, on height only, does at most 5 J
// a stride (the gate's bound; the clock's fore-aft regulator did 26 to 39 J at
// speed). Its speed comes from its push-off, regulated stride to stride: the
// evaluated strides realise the intended speed within the gate's +-5 % (without
// the regulator, 0.91 of 1.16 m/s). Its heel lands when the foot gets there
// (the catch from 96 %), so the gate's heel-strike targets hold too: slip at
// most 5 mm a stance, fore-aft reaction within 0.3 BW, first vertical peak 0.9
// to 1.3 BW (caught from 85 %: 24 mm, -0.53 BW at 1.1 m/s).
TEST(RigGate, TheStatePersonWalksItsOwnRepeatingStrides) {
  biomech::Scenario s = idealKneeWalk(1.16);
  s.walk.person = biomech::Person::State;
  // The gate's accuracy (examples/sweeps/rig_gate_state.yaml): at the default
  // 1e-6 the ledger's residual is 1.8 to 2.6e-6 J a stride, at 1e-7 under 1e-6.
  s.sim.accuracy = 1e-7;
  const biomech::RunResult r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.gait);
  EXPECT_EQ(r.gait->falls, 0);
  EXPECT_EQ(r.gait->mean.trips, 0);
  EXPECT_EQ(r.gait->mean.buckling_events, 0);
  std::printf("  realised %.3f m/s of %.2f\n", r.gait->mean.speed_mps, s.gait.speed_mps);
  EXPECT_NEAR(r.gait->mean.speed_mps, s.gait.speed_mps, 0.05 * s.gait.speed_mps);
  // Stride times from the prosthetic foot's contact onsets (20 N, as force plates).
  std::vector<double> onsets;
  for (size_t i = 1; i < r.walk_rows.size(); ++i)
    if (r.walk_rows[i].grf_y_n > 20 && r.walk_rows[i - 1].grf_y_n <= 20) onsets.push_back(r.rows[i].time_s);
  ASSERT_GE(onsets.size(), 10u);
  std::vector<double> strides;
  for (size_t i = 2; i < onsets.size(); ++i) strides.push_back(onsets[i] - onsets[i - 1]);  // past the start's
  double mean = 0, var = 0;
  for (double d : strides) mean += d / strides.size();
  for (double d : strides) var += (d - mean) * (d - mean) / (strides.size() - 1);
  std::printf("  %zu strides of %.3f s, SD %.2f %%\n", strides.size(), mean, 100 * std::sqrt(var) / mean);
  EXPECT_LE(std::sqrt(var), 0.02 * mean);
  // The gate's "events once per stride, in order": the knee's load sensor sees
  // heel strike, foot flat, heel off and toe-off, each once, in this order, in
  // every stride (the run starts in stance, so its first event is a heel strike
  // only from the second stride on).
  std::vector<int> events;
  for (const auto& w : r.walk_rows)
    if (w.gait_event != 0) events.push_back(w.gait_event);
  size_t first = 0;
  while (first < events.size() && events[first] != 1) ++first;
  ASSERT_GE(events.size() - first, 40u);
  for (size_t i = first; i < events.size(); ++i) EXPECT_EQ(events[i], 1 + static_cast<int>((i - first) % 4)) << i;
  const double W = r.gait->body_weight_n;
  for (size_t i = 0; i < r.walk_rows.size(); ++i) {
    if (r.rows[i].time_s < r.metrics.eval_start_s) continue;
    ASSERT_LE(std::abs(r.walk_rows[i].grf_x_n), 0.3 * W) << r.rows[i].time_s;
  }
  for (const auto& st : r.gait->strides) {
    EXPECT_LE(st.foot_slip_mm, 5.0) << "stride " << st.index;
    EXPECT_GE(st.grf_first_peak_bw, 0.9) << "stride " << st.index;
    EXPECT_LE(st.grf_first_peak_bw, 1.3) << "stride " << st.index;
    EXPECT_LE(std::abs(st.work_j[static_cast<int>(biomech::WorkChannel::Regulator)]), 5.0) << "stride " << st.index;
    const double largest = mrknee::testing::largestWork(st);
    EXPECT_LT(std::abs(st.energy_residual_j), 1e-3 * largest) << "stride " << st.index;
    EXPECT_LE(std::abs(st.energy_residual_j), 1e-6) << "stride " << st.index;  // the gate's target
  }
}

// Uphill the pattern itself lands flexed (24 deg at +5 deg and 1.1 m/s, Embry
// 2018's model), so the state person's terminal catch waits for the knee below
// the pattern's own landing knee plus a margin, not below the level 20 deg: with
// the fixed bound the catch gave up waiting in 10 of the 12 strides. Its strides
// still vary (stride-time SD 14 % here): docs/GAIT_RIG.md, "The sound leg lifts vertically".
TEST(RigGate, UphillTheStatePersonsCatchWaitsForThePatternsOwnLanding) {
  biomech::Scenario s = idealKneeWalk(1.1);
  s.walk.person = biomech::Person::State;
  s.terrain.type = biomech::TerrainType::Ramp;
  s.terrain.incline_rad = 5.0 * M_PI / 180;
  const biomech::RunResult r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.gait);
  for (const auto& f : r.gait->failures) {
    EXPECT_NE(f.kind, biomech::FailureKind::Catch) << "at " << f.time_s << " s";
    EXPECT_NE(f.kind, biomech::FailureKind::Trip) << "at " << f.time_s << " s";
    EXPECT_NE(f.kind, biomech::FailureKind::Buckling) << "at " << f.time_s << " s";
  }
}

// Uphill the straight prosthetic stance leaves the hip low (about 60 mm a step
// at +5 deg), and the sound leg lifts it back in its own stance. Lifting along
// the leg from a foot ahead of the body also brakes it: the body then stalled
// on its next prosthetic stance, and the swing foot caught the slope
// (walk.state.sound_lift: along-leg, the earlier model: 2 trips here, trips at
// +7.5 and +10 deg over the whole gate, falls at +10 deg up to 1.0 m/s). Lifted
// vertically, as knee and hip extensors can, the same walk has no trip or fall
// (docs/GAIT_RIG.md, "The sound leg lifts vertically"; not the default, for the
// reason given there and in person_params.h).
TEST(RigGate, UphillTheSoundLegLiftsTheBodyWithoutBrakingIt) {
  auto uphill = [](biomech::SoundLift lift) {
    biomech::Scenario s = idealKneeWalk(1.2);
    s.walk.person = biomech::Person::State;
    s.rig.person.sound_lift = lift;
    s.terrain.type = biomech::TerrainType::Ramp;
    s.terrain.incline_rad = 7.5 * M_PI / 180;
    return biomech::run(s);
  };
  const biomech::RunResult vertical = uphill(biomech::SoundLift::Vertical);
  ASSERT_TRUE(vertical.complete) << vertical.failure;
  ASSERT_TRUE(vertical.gait);
  EXPECT_EQ(vertical.gait->falls, 0);
  EXPECT_EQ(vertical.gait->mean.trips, 0);
  // The control: the same walk lifted along the leg trips or falls.
  const biomech::RunResult along = uphill(biomech::SoundLift::AlongLeg);
  ASSERT_TRUE(along.gait);
  EXPECT_GT(along.gait->mean.trips + along.gait->falls, 0);
}
