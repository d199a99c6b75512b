// The damper laws' force as templates of the scalar type, so that the passivity
// bound (bound/) differentiates the very law the simulator runs (with Eigen's
// AutoDiffScalar) instead of a second copy of it. sigmoidForce and binghamForce
// are these templates at double. Units as the laws: mm, mm/s, N, A.
#pragma once

#include <cmath>

#include "actuators/bingham.h"
#include "actuators/sigmoid.h"

namespace mrknee::actuators {

template <class T>
T sigmoidFmT(const SigmoidParams& p, const T& current_a) {
  using std::tanh;
  if (p.fm_dependence == CurrentDependence::Linear) return p.b1_n_per_a * current_a + p.c1_n;
  return p.sat_c1_n + p.sat_b1_n_per_a * p.i_sat_a * tanh(current_a / p.i_sat_a);
}

// F = Fm tanh(a u / 2) + C0 u + f0, u = v + k x (seed eq. 13): (1 - e^{-au}) /
// (1 + e^{-au}) is tanh(au/2), written so that it cannot overflow for large |u|.
template <class T>
T sigmoidForceT(const SigmoidParams& p, const T& current_a, const T& x_mm, const T& v_mm_s) {
  using std::tanh;
  const T u = v_mm_s + p.k_per_s * x_mm;
  return sigmoidFmT(p, current_a) * tanh(0.5 * p.a_s_per_mm * u) + p.c0_ns_per_mm * u +
         (p.b2_n_per_a * current_a + p.c2_n);
}

template <class T>
T binghamForceT(const BinghamParams& p, const T& current_a, const T& v_mm_s) {
  using std::tanh;
  const T s = tanh(v_mm_s / p.v_smooth_mm_s);
  return (p.fc_a_n + p.fc_b_n_per_a * current_a) * s + (p.c0_a_ns_per_mm + p.c0_b_ns_per_mm_a * current_a) * v_mm_s +
         p.f0_n;
}

}  // namespace mrknee::actuators
