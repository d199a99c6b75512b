// Test 3: the damper law against the seed's Table 4, and the coil lag.
#include <gtest/gtest.h>

#include <cmath>

#include "actuators/sigmoid.h"
#include "biomech/run.h"

using namespace mrknee;

TEST(DamperLaw, CurrentLinesFromTable4MatchModelMd) {
  // MODEL.md: a least-squares line through Table 4 gives b1 = 58.70 N/A,
  // c1 = 3.88 N, b2 = -2.93 N/A, c2 = 0.34 N (printed to two decimals).
  const auto p = actuators::seedSigmoidParams();
  EXPECT_NEAR(p.b1_n_per_a, 58.70, 0.005);
  EXPECT_NEAR(p.c1_n, 3.88, 0.005);
  EXPECT_NEAR(p.b2_n_per_a, -2.93, 0.005);
  EXPECT_NEAR(p.c2_n, 0.34, 0.006);
}

TEST(DamperLaw, AveragesOfTable4AreTheSeedsConstants) {
  // Seed section 3.3: a, k, C0 are replaced by their averages 0.32, -0.47, 0.33.
  double a = 0, k = 0, c0 = 0;
  for (const auto& r : actuators::seedTable4()) {
    a += r.a_s_per_mm / 6;
    k += r.k_per_s / 6;
    c0 += r.c0_ns_per_mm / 6;
  }
  const actuators::SigmoidParams p;
  EXPECT_NEAR(a, p.a_s_per_mm, 0.005);  // rounding to two decimals
  EXPECT_NEAR(k, p.k_per_s, 0.005);
  EXPECT_NEAR(c0, p.c0_ns_per_mm, 0.005);
}

TEST(DamperLaw, AveragedModelAgainstEachTable4Row) {
  // The seed's 15 mm / 1 Hz test (Fig. 9). The averaged model differs from each
  // row's own fit because a, k, C0 are averaged and Fm, f0 are lines although Fm
  // saturates above 1.6 A (MODEL.md). Bound: a quarter of the row's peak force;
  // the gap must grow toward saturation, largest at 2 A.
  const auto avg = actuators::seedSigmoidParams();
  double worst_rel = 0, worst_current = -1;
  for (const auto& r : actuators::seedTable4()) {
    double max_diff = 0, peak = 0;
    for (int i = 0; i < 4000; ++i) {
      const double t = i / 4000.0, w = 2 * M_PI;
      const double x = 15 * std::sin(w * t), v = 15 * w * std::cos(w * t);
      const double f_row = actuators::sigmoidForceRow(r, x, v);
      max_diff = std::max(max_diff, std::abs(actuators::sigmoidForce(avg, r.current_a, x, v) - f_row));
      peak = std::max(peak, std::abs(f_row));
    }
    const double rel = max_diff / peak;
    std::printf("  Table 4 row %.1f A: peak %.1f N, averaged model off by up to %.2f N (%.1f %%)\n", r.current_a, peak,
                max_diff, 100 * rel);
    EXPECT_LT(rel, 0.25) << "at " << r.current_a << " A";
    if (rel > worst_rel) {
      worst_rel = rel;
      worst_current = r.current_a;
    }
  }
  EXPECT_EQ(worst_current, 2.0);
}

TEST(DamperLaw, SeedBenchForcesAtZeroAndTwoAmps) {
  // MODEL.md: the model gives about 147 N at 2 A (the seed measured 147.7 N) but
  // about 35 N at 0 A where the seed measured 22.4 N: the gap is reported, not hidden.
  const auto p = actuators::seedSigmoidParams();
  const auto two = actuators::sinusoidalForceExtremes(p, 2.0, 15, 1);
  const auto zero = actuators::sinusoidalForceExtremes(p, 0.0, 15, 1);
  EXPECT_NEAR(two.max_n, 147.7, 1.5);
  EXPECT_NEAR(zero.max_n, 35.4, 0.5);
  // Closed form of the peak: u_max = A sqrt(w^2 + k^2), tanh saturated.
  const double u = 15 * std::hypot(2 * M_PI, p.k_per_s);
  EXPECT_NEAR(two.max_n, (2 * p.b1_n_per_a + p.c1_n) * std::tanh(p.a_s_per_mm * u / 2) + p.c0_ns_per_mm * u +
                             2 * p.b2_n_per_a + p.c2_n, 0.01);
}

TEST(DamperLag, StepResponseIsTheExponential) {
  // Coil current in the Simbody element: I(t) = Icmd (1 - exp(-t / tau)) for a
  // step from 0 A at t = 0, held by the constant controller.
  biomech::Scenario s;
  s.controller.type = "constant";
  s.controller.constant_current_a = 1.5;
  s.damper.initial_current_a = 0.0;
  s.damper.tau_s = 0.010;
  s.sim.cycles = 1;
  s.sim.integrator = biomech::IntegratorKind::RkMerson;  // error-controlled, at the accuracy below (the bench's default is fixed-rk2)
  s.sim.accuracy = 1e-10;
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  double worst = 0;
  for (const auto& row : r.rows) {
    const double expected = 1.5 * (1 - std::exp(-row.time_s / 0.010));
    worst = std::max(worst, std::abs(row.current_a - expected));
  }
  std::printf("  lag step response: max deviation %.3g A over %zu samples\n", worst, r.rows.size());
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(r.rows.back().current_a, 1.5, 1e-9);
}
