// The stance-aware FSM (controllers/fsm_law.h, WalkFsmState) on synthetic gait
// cycles, and the bench FSM unchanged when there is no load sensor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "base/units.h"
#include "controllers/fsm_law.h"

using namespace mrknee;
using controllers::WalkFsmState;

namespace {
constexpr double kBw = 736.0;  // 75 kg
constexpr double kDt = 1e-3;   // 1 kHz

// Distinct currents, none a default, so that a state given another's level fails.
controllers::FsmParams distinctCurrents() {
  controllers::FsmParams p;
  p.walk.stance_flexion_a = 1.7;
  p.walk.stance_extension_a = 0.9;
  p.walk.pre_swing_a = 0.05;
  p.walk.swing_flexion_a = 0.2;
  p.walk.swing_extension_a = 0.45;
  return p;
}

double expectedCurrent(const controllers::FsmParams& p, WalkFsmState s) {
  switch (s) {
    case WalkFsmState::StanceFlexion: return 1.7;
    case WalkFsmState::StanceExtension: return 0.9;
    case WalkFsmState::PreSwing: return 0.05;
    case WalkFsmState::SwingFlexion: return 0.2;
    case WalkFsmState::SwingExtension: return 0.45;
  }
  (void)p;
  return -1;
}

// A smooth step from a to b over [k0, k1] (half cosine): value and rate (1/s).
struct Blend {
  double value, rate;
};
Blend blend(double a, double b, int k0, int k1, int k) {
  const double s = std::clamp(double(k - k0) / (k1 - k0), 0.0, 1.0);
  const double T = (k1 - k0) * kDt;
  return {a + (b - a) * (1 - std::cos(M_PI * s)) / 2, (k > k0 && k < k1) ? (b - a) * M_PI / 2 * std::sin(M_PI * s) / T : 0.0};
}

// One synthetic 1 s cycle sampled at 1 kHz (sample k of 1000). Load: rises to
// 1 BW over samples 0..47, held, falls to 0 over 503..600 (toe-off), then swing.
// CoP: heel sphere (-0.05 m) at 0 to toe sphere (+0.16 m) at 601 (odd lengths:
// no threshold falls exactly on a sample). Knee: a 15 deg stance-flexion bump
// over 0..380 (flexing to 190, extending after), then flexing to 35 deg at 600
// and to a 60 deg swing peak at 730, extending to 0 at 1000.
controllers::Measurement cycleSample(int k, double cop_end_m = 0.16) {
  controllers::Measurement m;
  m.t_s = k * kDt, m.dt_s = kDt;
  m.gait_percent = k / 10.0;
  m.has_load = true;
  m.body_weight_n = kBw;
  double load = 0;
  if (k < 47) load = double(k) / 47;
  else if (k < 503) load = 1.0;
  else if (k < 600) load = double(600 - k) / 97;
  m.pylon_axial_n = load * kBw;
  const double cop = -0.05 + (cop_end_m + 0.05) * std::min(k, 601) / 601.0;
  m.pylon_moment_nm = -cop * m.pylon_axial_n;  // positive when the CoP is behind the pylon
  Blend knee{0, 0};
  if (k <= 190) knee = blend(0, 15 * kRadPerDeg, 0, 190, k);
  else if (k <= 380) knee = blend(15 * kRadPerDeg, 0, 190, 380, k);
  else if (k <= 600) knee = blend(0, 35 * kRadPerDeg, 380, 600, k);
  else if (k <= 730) knee = blend(35 * kRadPerDeg, 60 * kRadPerDeg, 600, 730, k);
  else knee = blend(60 * kRadPerDeg, 0, 730, 1000, k);
  m.knee_rad = knee.value, m.knee_d = knee.rate;
  return m;
}

struct Transition {
  int sample;
  WalkFsmState to;
};
}  // namespace

TEST(FsmWalk, WalksThroughItsFiveStatesInOrderWithTheirCurrents) {
  const controllers::FsmParams p = distinctCurrents();
  const controllers::FsmLaw law(p);
  controllers::LawMemory mem;
  std::vector<Transition> seen;
  double max_knee_in_swing_flexion = 0;
  for (int cycle = 0; cycle < 2; ++cycle) {
    for (int k = 0; k < 1000; ++k) {
      const int prev = mem.fsm_state;
      const auto out = law.compute(cycleSample(k), mem);
      const auto s = static_cast<WalkFsmState>(mem.fsm_state);
      ASSERT_GE(mem.fsm_state, 4) << "walking states are 4..8, apart from the bench's";
      ASSERT_LE(mem.fsm_state, 8);
      EXPECT_DOUBLE_EQ(out.current_cmd_a, expectedCurrent(p, s)) << controllers::walkFsmStateName(s) << " at " << k;
      if (seen.empty() || mem.fsm_state != prev) seen.push_back({cycle * 1000 + k, s});
      if (s == WalkFsmState::SwingFlexion) {
        max_knee_in_swing_flexion = std::max(max_knee_in_swing_flexion, cycleSample(k).knee_rad);
        // Swing flexion records its peak flexion.
        EXPECT_DOUBLE_EQ(mem.fsm_peak_flexion_rad, max_knee_in_swing_flexion) << k;
      } else {
        max_knee_in_swing_flexion = 0;
      }
    }
  }
  // The first sample is unloaded: the end of a swing (a walk starts at heel strike).
  const std::vector<WalkFsmState> order{WalkFsmState::SwingExtension, WalkFsmState::StanceFlexion,
                                        WalkFsmState::StanceExtension, WalkFsmState::PreSwing,
                                        WalkFsmState::SwingFlexion,   WalkFsmState::SwingExtension};
  ASSERT_EQ(seen.size(), 11u);  // the initial state, then five transitions a cycle
  for (size_t i = 0; i < seen.size(); ++i)
    EXPECT_EQ(seen[i].to, order[i < 6 ? i : 1 + (i - 6)]) << i << " at " << seen[i].sample;
  // Where, from the thresholds on the profile:
  EXPECT_EQ(seen[0].sample, 0);
  // heel strike: the load first exceeds 0.4 BW at 19/47;
  EXPECT_EQ(seen[1].sample, 19);
  // stance extension: extending faster than 10 deg/s, a few samples past the bump's peak at 190;
  EXPECT_GT(seen[2].sample, 190);
  EXPECT_LT(seen[2].sample, 200);
  // pre-swing: the CoP reaches 0.09 m at 401 of 601 (0.14 / 0.21 = 400.67), under 1 BW;
  EXPECT_EQ(seen[3].sample, 401);
  // swing flexion: the load below 0.05 BW, 4 samples before toe-off (4/97 < 0.05 < 5/97);
  EXPECT_EQ(seen[4].sample, 596);
  // swing extension: the first extending sample after the 60 deg peak at 730;
  EXPECT_EQ(seen[5].sample, 731);
  // and the next heel strike.
  EXPECT_EQ(seen[6].sample, 1019);
  EXPECT_EQ(seen[10].sample, 1731);
}

TEST(FsmWalk, PreSwingOnUnloadingWhenTheCopStaysBack) {
  // The CoP never passes 0.09 m (it ends at 0.05 m): the load falling below
  // 0.15 BW releases the knee instead, at (600 - k) / 97 < 0.15, k = 586.
  const controllers::FsmLaw law(distinctCurrents());
  controllers::LawMemory mem;
  int pre_swing_at = -1;
  for (int k = 0; k < 1000 && pre_swing_at < 0; ++k) {
    law.compute(cycleSample(k, 0.05), mem);
    if (mem.fsm_state == static_cast<int>(WalkFsmState::PreSwing)) pre_swing_at = k;
  }
  EXPECT_EQ(pre_swing_at, 586);
}

TEST(FsmWalk, CopForwardIsNotTrustedUnderALightLoad) {
  const controllers::FsmParams p;
  controllers::Measurement m;
  m.has_load = true, m.body_weight_n = kBw;
  m.pylon_axial_n = 0.2 * kBw;                 // above the 0.15 BW release, below the 0.25 BW trust
  m.pylon_moment_nm = -0.12 * m.pylon_axial_n;  // CoP 0.12 m forward
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::StanceFlexion, m, 0), WalkFsmState::StanceFlexion);
  m.pylon_axial_n = 0.3 * kBw, m.pylon_moment_nm = -0.12 * m.pylon_axial_n;
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::StanceFlexion, m, 0), WalkFsmState::PreSwing);
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::StanceExtension, m, 0), WalkFsmState::PreSwing);
  // Pre-swing holds under load, whatever the CoP: only the foot leaving ends it.
  m.pylon_moment_nm = +0.05 * m.pylon_axial_n;
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::PreSwing, m, 0), WalkFsmState::PreSwing);
  m.pylon_axial_n = 0.04 * kBw;
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::PreSwing, m, 0), WalkFsmState::SwingFlexion);
  // No body weight configured: never loaded.
  m.body_weight_n = 0, m.pylon_axial_n = 1000;
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::SwingExtension, m, 0), WalkFsmState::SwingExtension);
}

TEST(FsmWalk, ShortSwingWaitsForTheMinimumFlexionAndLandsInStance) {
  const controllers::FsmParams p;  // 20 deg minimum swing flexion
  controllers::Measurement m;
  m.has_load = true, m.body_weight_n = kBw;
  m.knee_rad = 15 * kRadPerDeg, m.knee_d = -1.0;  // extending after a 15 deg peak
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::SwingFlexion, m, 15 * kRadPerDeg), WalkFsmState::SwingFlexion);
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::SwingFlexion, m, 25 * kRadPerDeg), WalkFsmState::SwingExtension);
  m.knee_d = 0.5;  // still flexing past the minimum: stays
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::SwingFlexion, m, 25 * kRadPerDeg), WalkFsmState::SwingFlexion);
  m.pylon_axial_n = 0.5 * kBw;  // landed without the swing's extension: stance damping
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::SwingFlexion, m, 15 * kRadPerDeg), WalkFsmState::StanceFlexion);
  m.pylon_axial_n = 0.35 * kBw;  // below 0.4 BW: not yet
  EXPECT_EQ(controllers::FsmLaw::nextWalk(p.walk, WalkFsmState::SwingExtension, m, 0), WalkFsmState::SwingExtension);
  EXPECT_STREQ(controllers::walkFsmStateName(WalkFsmState::PreSwing), "pre_swing");
  EXPECT_STREQ(controllers::walkFsmStateName(WalkFsmState::SwingExtension), "swing_extension");
}

namespace {
// The bench FSM as it was before the walking states (commit 2caeca1), written
// out again as the reference: the gait clock wrapping is heel strike, the knee
// extending ends stance flexion, swing starts at swing_start_pct, late swing
// after the swing's flexion peak.
int oldNext(const controllers::FsmParams& p, int s, const controllers::Measurement& m, double last_pct) {
  if (m.gait_percent < last_pct) return 0;
  if (s == 0) return m.gait_percent >= p.swing_start_pct ? 2 : m.knee_d < -p.extension_rate_rad_s ? 1 : 0;
  if (s == 1) return m.gait_percent >= p.swing_start_pct ? 2 : 1;
  if (s == 2) return (m.knee_d < 0 && m.knee_rad > p.swing_min_flexion_rad) ? 3 : 2;
  return 3;
}
}  // namespace

TEST(FsmWalk, WithoutALoadSensorTheBenchFsmIsUnchanged) {
  const controllers::FsmParams p;
  const controllers::FsmLaw law(p);
  const double levels[4] = {p.stance_flexion_a, p.stance_extension_a, p.early_swing_a, p.late_swing_a};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> knee(-0.1, 1.3), rate(-6, 6), load(0, 2000), moment(-150, 150);
  controllers::LawMemory mem;
  int ref_state = 0;
  double ref_last = 0;
  int visits[4] = {0, 0, 0, 0};
  double pct = 0;
  for (int k = 0; k < 20000; ++k) {
    pct += 0.1 + 0.4 * (k % 7) / 7.0;  // uneven steps through the cycle, wrapping
    if (pct >= 100) pct -= 100;
    controllers::Measurement m;
    m.gait_percent = pct, m.knee_rad = knee(rng), m.knee_d = rate(rng);
    // Load-sensor fields filled in but has_load false: they must be ignored.
    m.pylon_axial_n = load(rng), m.pylon_moment_nm = moment(rng), m.body_weight_n = kBw;
    m.gait_event = k % 5;
    const auto out = law.compute(m, mem);
    ref_state = oldNext(p, ref_state, m, ref_last);
    ref_last = pct;
    ASSERT_EQ(mem.fsm_state, ref_state) << k;
    ASSERT_EQ(out.current_cmd_a, levels[ref_state]) << k;
    ASSERT_EQ(mem.last_gait_percent, ref_last);
    ASSERT_EQ(mem.fsm_peak_flexion_rad, 0.0);  // the bench never touches the walking memory
    ASSERT_TRUE(std::isnan(out.desired_torque_nm));
    ++visits[ref_state];
  }
  for (int s = 0; s < 4; ++s) EXPECT_GT(visits[s], 100) << "the sweep must visit every bench state";
}
