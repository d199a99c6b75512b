// Test 5: the inverse model and the passivity decision.
#include <gtest/gtest.h>

#include <cmath>

#include "actuators/sigmoid.h"
#include "controllers/laws.h"

using namespace mrknee;

TEST(InverseModel, ForwardOfInverseIsTheWantedForceWhereReachable) {
  const auto p = actuators::seedSigmoidParams();
  const double i_max = 2.0;
  int reachable = 0, unreachable = 0;
  for (double x = -20; x <= 20; x += 5) {
    for (double v = -150; v <= 150; v += 7.5) {
      const double f0 = actuators::sigmoidForce(p, 0, x, v), f1 = actuators::sigmoidForce(p, i_max, x, v);
      for (double f = -200; f <= 200; f += 2.5) {
        const auto inv = actuators::sigmoidInverse(p, f, x, v, i_max);
        ASSERT_GE(inv.current_a, 0.0);
        ASSERT_LE(inv.current_a, i_max);
        const bool inside = (f - f0) * (f - f1) <= 0;  // between the forces of 0 A and Imax
        EXPECT_EQ(inv.reachable, inside) << x << " " << v << " " << f;
        if (inside) {
          ++reachable;
          EXPECT_NEAR(actuators::sigmoidForce(p, inv.current_a, x, v), f, 1e-9 * (1 + std::abs(f)));
        } else {
          ++unreachable;
          // Out of reach: zero current on the side no current reaches, Imax beyond Imax.
          const double nearest = std::abs(f - f0) < std::abs(f - f1) ? 0.0 : i_max;
          EXPECT_EQ(inv.current_a, nearest) << x << " " << v << " " << f;
        }
      }
    }
  }
  EXPECT_GT(reachable, 1000);
  EXPECT_GT(unreachable, 1000);
}

TEST(InverseModel, ADamperCannotPushTheKneeTheWayItMoves) {
  // Knee flexing at 2 rad/s at 40 deg: the damper lengthens and can only resist
  // flexion, i.e. push toward extension (positive torque on theta2). A torque
  // that would flex the knee further gets no current and is saturated.
  const controllers::NominalModel nominal;
  const double knee = 40 * M_PI / 180, knee_d = 2.0;
  const auto helps = controllers::torqueToCurrent(nominal, 2.0, knee, knee_d);
  EXPECT_FALSE(helps.saturated);
  EXPECT_GT(helps.current_cmd_a, 0.0);
  const auto pushes = controllers::torqueToCurrent(nominal, -2.0, knee, knee_d);
  EXPECT_TRUE(pushes.saturated);
  EXPECT_EQ(pushes.current_cmd_a, 0.0);
  const auto too_much = controllers::torqueToCurrent(nominal, 500.0, knee, knee_d);
  EXPECT_TRUE(too_much.saturated);
  EXPECT_EQ(too_much.current_cmd_a, nominal.damper.i_max_a);
}
