// The ideal damper (controller.actuator ideal-damper, biomech/knee_torque.h): the
// wanted torque where it opposes the knee's motion, nothing where it would drive
// it. It is the control experiment that tells what no passive knee can do from
// what the seed's damper cannot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "biomech/knee_torque.h"
#include "biomech/run.h"
#include "walk_scenarios.h"

using namespace mrknee;

// Against its closed form, over wanted torques and rates of both signs: never
// positive power, the wanted torque exactly where a damper of at most c_max can
// give it, c_max |rate| where more is wanted, and 0 where it would drive the knee.
TEST(IdealDamper, GivesTheWantedTorqueOnlyWhereADamperCould) {
  const double c_max = 50;
  for (double wanted = -120; wanted <= 120; wanted += 7.5)
    for (double rate = -10; rate <= 10; rate += 0.37) {
      const double tau = biomech::passiveTorque(wanted, rate, c_max);
      EXPECT_LE(tau * rate, 0.0) << wanted << " N m at " << rate << " rad/s";
      if (wanted * rate > 0) {
        EXPECT_EQ(tau, 0.0) << wanted << " at " << rate;
      } else if (std::abs(wanted) <= c_max * std::abs(rate)) {
        EXPECT_NEAR(tau, wanted, 1e-12) << wanted << " at " << rate;
      } else {
        EXPECT_NEAR(tau, -c_max * rate, 1e-12) << wanted << " at " << rate;
      }
    }
  // Continuous through rest: the torque vanishes with the rate, at most c_max |rate|.
  for (double rate : {1e-3, -1e-3, 1e-9, -1e-9, 0.0})
    EXPECT_LE(std::abs(biomech::passiveTorque(80, rate, c_max)), c_max * std::abs(rate) + 1e-15) << rate;
}

// Walking with it: the knee actuator's channel of the work ledger takes energy
// out in every stride (its power, -c rate^2, is never positive), and the ledger
// still balances.
TEST(IdealDamper, AWalkingKneeOnlyDissipates) {
  biomech::Scenario s = mrknee::testing::libraryWalk(1.1);
  s.controller.type = "sosmc";
  s.controller.actuator = biomech::Actuator::IdealDamper;
  s.sim.cycles = 4;
  s.sim.eval_cycles = 3;
  const biomech::RunResult r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_TRUE(r.gait);
  ASSERT_EQ(r.gait->strides.size(), 3u);
  for (const auto& st : r.gait->strides) {
    const double knee = st.work_j[static_cast<int>(biomech::WorkChannel::KneeActuator)];
    std::printf("  stride %d: knee actuator %.3f J\n", st.index, knee);
    EXPECT_LT(knee, -1.0) << "stride " << st.index;  // it does brake the swing
    const double largest = mrknee::testing::largestWork(st);
    EXPECT_LT(std::abs(st.energy_residual_j), 1e-3 * largest) << "stride " << st.index;
  }
}

// The control experiment behind the README's account of the fast falls: at
// 1.78 m/s the SOSMC on the seed's damper falls (its damper gives at most about
// 12 N m of the 36 it wants in swing), and on the ideal damper, which applied up
// to 34 N m there, it walks. What fails is the seed damper's strength, not passivity.
TEST(IdealDamper, AtFastWalkingTheSeedsDamperFallsWhereAPassiveKneeWalks) {
  biomech::Scenario s = mrknee::testing::libraryWalk(1.78);
  s.controller.type = "sosmc";
  s.sim.cycles = 6;
  s.sim.eval_cycles = 4;
  auto swingTorque = [](const biomech::RunResult& r) {
    double most = 0;
    for (size_t i = 0; i < r.rows.size(); ++i)
      if (r.walk_rows[i].grf_y_n < 1) most = std::max(most, std::abs(r.rows[i].knee_torque_nm));
    return most;
  };
  const biomech::RunResult seed = biomech::run(s);
  EXPECT_FALSE(seed.complete);
  EXPECT_LT(swingTorque(seed), 15.0);
  s.controller.actuator = biomech::Actuator::IdealDamper;
  const biomech::RunResult ideal = biomech::run(s);
  ASSERT_TRUE(ideal.complete) << ideal.failure;
  EXPECT_EQ(ideal.gait->falls, 0);
  EXPECT_GT(swingTorque(ideal), 25.0);
}
