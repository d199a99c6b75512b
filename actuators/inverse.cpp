#include "actuators/inverse.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrknee::actuators {

InverseResult affineInverse(double f_zero, double gain, double force_n, double i_max_a) {
  const double need = force_n - f_zero;
  InverseResult r;
  if (need == 0.0) {
    r.reachable = true;
    return r;
  }
  // Passivity: current can only move the force in the direction of `gain`.
  if (gain == 0.0 || (need > 0.0) != (gain > 0.0)) return r;
  const double i = need / gain;
  // A force the law made at exactly Imax comes back a few ulps above it: the
  // law sums f_zero + gain * I in its own order. Within that rounding (8 ulps of
  // the terms' magnitude, in amperes) it is reachable, at Imax (issue 25).
  const double rounding = 8 * std::numeric_limits<double>::epsilon() * (std::abs(f_zero) + std::abs(gain) * i_max_a) /
                          std::abs(gain);
  r.reachable = i <= i_max_a + rounding;
  r.current_a = std::min(i, i_max_a);
  return r;
}

InverseResult numericInverse(const std::function<double(double)>& force_of_current, double force_n,
                             double i_max_a) {
  // 64 intervals: the laws here bend at most once over the current range (the
  // saturating Fm line), so a bracket is never missed between grid points unless
  // the force doubles back inside one interval of Imax / 64.
  constexpr int kGrid = 64;
  InverseResult r;
  double lo = 0.0, f_lo = force_of_current(0.0) - force_n;
  if (f_lo == 0.0) {
    r.reachable = true;
    return r;
  }
  const double f_zero = f_lo;
  for (int k = 1; k <= kGrid; ++k) {
    const double hi = i_max_a * k / kGrid, f_hi = force_of_current(hi) - force_n;
    if ((f_lo < 0) != (f_hi < 0) || f_hi == 0.0) {
      double a = lo, b = hi, fa = f_lo;
      for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
        const double m = 0.5 * (a + b), fm = force_of_current(m) - force_n;
        if (fm == 0.0) a = b = m;
        else if ((fm < 0) == (fa < 0)) a = m, fa = fm;
        else b = m;
      }
      r.reachable = true;
      r.current_a = 0.5 * (a + b);
      return r;
    }
    lo = hi;
    f_lo = f_hi;
  }
  // Out of reach: the nearer end.
  r.current_a = std::abs(f_lo) < std::abs(f_zero) ? i_max_a : 0.0;
  return r;
}

}  // namespace mrknee::actuators
