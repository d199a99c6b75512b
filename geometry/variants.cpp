#include "geometry/variants.h"
#include "base/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mrknee::geometry {

namespace {

double armAt(const Stations& s, double phi) { return damperKinematics(s, phi).moment_arm_m; }

std::string fixed1(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}
}  // namespace

std::optional<double> toggleWithin(const Stations& s, double lo, double hi) {
  // A 0.25 deg grid finds every sign change of a linkage with links longer than
  // a few mm (the moment arm has at most two zeros per turn), then bisection.
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / (0.25 * kRadPerDeg))));
  double a = lo, fa = armAt(s, lo);
  for (int i = 1; i <= n; ++i) {
    const double b = lo + (hi - lo) * i / n, fb = armAt(s, b);
    // A zero exactly at an end of the range is a touch, not a passage.
    if (fa != 0.0 && fb != 0.0 && (fa < 0) != (fb < 0)) {
      double x0 = a, x1 = b, f0 = fa;
      while (x1 - x0 > 1e-10) {
        const double m = 0.5 * (x0 + x1), fm = armAt(s, m);
        if (fm == 0.0) return m;
        if ((fm < 0) == (f0 < 0)) {
          x0 = m;
          f0 = fm;
        } else {
          x1 = m;
        }
      }
      return 0.5 * (x0 + x1);
    }
    if (fb == 0.0 && i < n) return b;
    a = b;
    fa = fb;
  }
  return std::nullopt;
}

VariantReport analyzeVariant(const VariantSpec& v, const GaitContext& g) {
  if (g.samples < 100) throw std::invalid_argument("geometry: sample the cycle at 1 % or finer");
  if (!(g.cycle_s > 0)) throw std::invalid_argument("geometry: the cycle time must be positive");
  const Stations st = stationsOf(v.linkage);
  VariantReport r;
  r.name = v.name;
  r.stroke_available_m = v.length_max_m - v.length_min_m;
  r.length_min_m_damper = v.length_min_m;
  r.length_max_m_damper = v.length_max_m;
  r.length_min_m = r.knee_min_deg = INFINITY;
  r.length_max_m = r.knee_max_deg = r.max_braking0_nm = r.max_braking_imax_nm = -INFINITY;
  for (int i = 0; i < g.samples; ++i) {
    const double p = static_cast<double>(i) / g.samples;
    const KneeAtPhase k = g.knee(p);
    CyclePoint c;
    c.gait_pct = 100.0 * p;
    c.knee_deg = k.knee_deg;
    c.knee_rate_rad_s = k.dknee_dphase_deg * kRadPerDeg / g.cycle_s;  // d/dt = (d/dp) / T
    const DamperKinematics dk = damperKinematics(st, k.knee_deg * kRadPerDeg);
    c.length_m = dk.length_m;
    c.moment_arm_m = dk.moment_arm_m;
    c.rate_m_s = dk.moment_arm_m * c.knee_rate_rad_s;  // dl/dt = (dl/dphi) dphi/dt
    const double x_mm = (c.length_m - v.ref_length_m) * 1e3, v_mm_s = c.rate_m_s * 1e3;
    // F * d is the torque toward extension; it brakes a flexing knee when positive.
    const double sense = c.knee_rate_rad_s >= 0 ? 1.0 : -1.0;
    c.braking0_nm = sense * g.law(0.0, x_mm, v_mm_s) * c.moment_arm_m;
    c.braking_imax_nm = sense * g.law(v.i_max_a, x_mm, v_mm_s) * c.moment_arm_m;
    r.length_min_m = std::min(r.length_min_m, c.length_m);
    r.length_max_m = std::max(r.length_max_m, c.length_m);
    r.knee_min_deg = std::min(r.knee_min_deg, c.knee_deg);
    r.knee_max_deg = std::max(r.knee_max_deg, c.knee_deg);
    r.max_braking0_nm = std::max(r.max_braking0_nm, c.braking0_nm);
    r.max_braking_imax_nm = std::max(r.max_braking_imax_nm, c.braking_imax_nm);
    r.cycle.push_back(c);
  }
  r.stroke_needed_m = r.length_max_m - r.length_min_m;
  r.fits = r.length_min_m >= v.length_min_m && r.length_max_m <= v.length_max_m;

  const double arm_end_deg = std::max(0.0, r.knee_max_deg) + 10.0;
  const int n = static_cast<int>(std::ceil(arm_end_deg / g.arm_step_deg));
  for (int i = 0; i <= n; ++i) {
    const double deg = std::min(arm_end_deg, i * g.arm_step_deg);
    const DamperKinematics dk = damperKinematics(st, deg * kRadPerDeg);
    r.arm.push_back({deg, dk.length_m, dk.moment_arm_m});
  }
  r.arm_10_m = armAt(st, 10 * kRadPerDeg);
  r.arm_30_m = armAt(st, 30 * kRadPerDeg);
  r.arm_60_m = armAt(st, 60 * kRadPerDeg);
  if (const auto t = toggleWithin(st, r.knee_min_deg * kRadPerDeg, r.knee_max_deg * kRadPerDeg)) r.toggle_deg = *t / kRadPerDeg;
  return r;
}

std::string toggleWarning(const VariantReport& r) {
  if (!r.toggle_deg) return "";
  return "variant " + r.name + " passes through a toggle (moment arm 0: B, C and D in line) at " +
         fixed1(*r.toggle_deg) + " deg knee flexion, inside the gait's range " + fixed1(r.knee_min_deg) + " to " +
         fixed1(r.knee_max_deg) + " deg: the damper cannot brake the knee there and reverses its action past it";
}

std::string strokeWarning(const VariantReport& r) {
  if (r.fits) return "";
  return "variant " + r.name + ": the gait needs damper lengths " + fixed1(r.length_min_m * 1e3) + " to " +
         fixed1(r.length_max_m * 1e3) + " mm (stroke " + fixed1(r.stroke_needed_m * 1e3) +
         " mm), outside the damper's " + fixed1(r.length_min_m_damper * 1e3) + " to " +
         fixed1(r.length_max_m_damper * 1e3) + " mm (stroke " + fixed1(r.stroke_available_m * 1e3) + " mm)";
}

}  // namespace mrknee::geometry
