// The prosthetic thigh of mode walk (biomech/prosthetic_thigh.h): its closed-form
// derivatives against central differences (a Simbody Motion needs q' and q''
// exact), the blend's limits, and the leg line's geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "biomech/prosthetic_thigh.h"
#include "biomech/scenario.h"
#include "gaits/gaits.h"

using namespace mrknee;

namespace {

biomech::Scenario walking() {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  return biomech::resolveDefaults(s);
}

struct Fixture {
  biomech::Scenario sc = walking();
  gaits::GaitReference ref{biomech::resolveGait(sc).curves, sc.gait.cycle_s};
  biomech::ProstheticThigh thigh{sc, ref};
};

}  // namespace

TEST(ProstheticThigh, DerivativesAreTheTimeDerivativesOfTheAngle) {
  // Central differences with h = 1e-5 s have a truncation error of about
  // h^2/6 |q'''| (q''' of order 1e3 rad/s^3 in the blends: 2e-8) and a rounding
  // error of eps/h (2e-11 on q'): tolerances of 1e-6 rad/s and 1e-3 rad/s^2. The
  // blends are C2, not C3 (the third derivative jumps at their ends), so the
  // samples sit half a grid step (1.4 ms) from every blend end; the ends are
  // checked for C2 below.
  Fixture f;
  const double T = f.sc.gait.cycle_s, h = 1e-5;
  for (int i = 0; i < 400; ++i) {
    const double t = T * (1 + (i + 0.5) / 400.0);
    const auto a = f.thigh.at(t), m = f.thigh.at(t - h), p = f.thigh.at(t + h);
    EXPECT_NEAR(a.d1, (p.value - m.value) / (2 * h), 1e-6) << "t = " << t;
    EXPECT_NEAR(a.d2, (p.d1 - m.d1) / (2 * h), 1e-3) << "t = " << t;
    const auto l = f.thigh.legLine(t), lm = f.thigh.legLine(t - h), lp = f.thigh.legLine(t + h);
    EXPECT_NEAR(l.d1, (lp.value - lm.value) / (2 * h), 1e-6) << "t = " << t;
    EXPECT_NEAR(l.d2, (lp.d1 - lm.d1) / (2 * h), 1e-3) << "t = " << t;
  }
}

TEST(ProstheticThigh, IsTwiceContinuouslyDifferentiableAtTheBlendEnds) {
  // A jump in q'' at a blend end would be a jump in the thigh's torque; a C2 blend
  // leaves only the O(dt) change of q'' over 2e-9 s.
  Fixture f;
  const double T = f.sc.gait.cycle_s, e = 1e-9;
  const auto& w = f.sc.walk;
  for (double pct : {w.thigh_release_start_pct, w.thigh_release_end_pct, w.thigh_catch_start_pct, 100.0}) {
    const double t = T * (1 + pct / 100);
    const auto a = f.thigh.at(t - e), b = f.thigh.at(t + e);
    EXPECT_NEAR(a.value, b.value, 1e-7) << pct << " %";
    EXPECT_NEAR(a.d1, b.d1, 1e-5) << pct << " %";
    EXPECT_NEAR(a.d2, b.d2, 1e-3) << pct << " %";
  }
}

TEST(ProstheticThigh, StanceTakesTheLegLineAndMidSwingTheHealthyThigh) {
  Fixture f;
  const double T = f.sc.gait.cycle_s;
  const auto& w = f.sc.walk;
  // Heel strike to the release: the leg line; release end to catch: the healthy thigh.
  for (double pct : {0.0, 20.0, w.thigh_release_start_pct}) {
    const double t = T * (1 + pct / 100);
    EXPECT_NEAR(f.thigh.at(t).value, f.thigh.legLine(t).value, 1e-12) << pct << " %";
  }
  for (double pct : {w.thigh_release_end_pct, 75.0, w.thigh_catch_start_pct}) {
    const double t = T * (1 + pct / 100);
    EXPECT_NEAR(f.thigh.at(t).value, f.ref.thighAt(t).value, 1e-12) << pct << " %";
  }
  // The leg line is the direction from hip to ankle of the reference's two segments.
  const double t = 1.1 * T;
  const auto r = f.ref.at(t);
  const double lt = f.sc.thigh.length_m, ls = f.sc.shank.length_m;
  const double x = lt * std::sin(r.thigh) + ls * std::sin(r.shank()), y = lt * std::cos(r.thigh) + ls * std::cos(r.shank());
  EXPECT_NEAR(f.thigh.legLine(t).value, std::atan2(x, y), 1e-14);
  // With stance_thigh healthy, the healthy thigh throughout.
  biomech::Scenario h = f.sc;
  h.walk.stance_thigh = biomech::StanceThigh::Healthy;
  biomech::ProstheticThigh healthy(h, f.ref);
  EXPECT_EQ(healthy.at(t).value, f.ref.thighAt(t).value);
}
