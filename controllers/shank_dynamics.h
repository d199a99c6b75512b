// The shank's equation of motion, written once for the control laws (doubles)
// and the passivity bound's plant (automatic differentiation): MODEL.md's
//   M22 th2'' + M21 th1'' + C2 + G2 = Q2,
//   M22 = I2 + m2 r2^2, M21 = m2 l1 r2 cos(th1 - th2), C2 = -m2 l1 r2 sin(th1 - th2) th1'^2,
//   G2 = m2 g r2 sin(th2)
// (tests/test_dynamics.cpp derives it from the Lagrangian). The thigh's motion
// is given (doubles); the shank angle may be any scalar type with cos and sin.
#pragma once

#include <cmath>

namespace mrknee::controllers {

// The shank on a pin at the end of the thigh: what the equation needs.
struct ShankBody {
  double thigh_length_m;      // l1
  double shank_mass_kg;       // m2
  double shank_com_m;         // r2, from the knee
  double shank_inertia_kgm2;  // I2 about the COM
  double gravity_m_s2;
};

template <class T>
struct ShankTermsOf {
  double m22;
  T m21, c2, g2;
};

template <class T>
ShankTermsOf<T> shankTermsOf(const ShankBody& b, double theta1, const T& theta2, double theta1_d) {
  using std::cos;
  using std::sin;
  const double m2 = b.shank_mass_kg, r2 = b.shank_com_m, l1 = b.thigh_length_m;
  ShankTermsOf<T> t;
  t.m22 = b.shank_inertia_kgm2 + m2 * r2 * r2;
  t.m21 = m2 * l1 * r2 * cos(theta1 - theta2);
  t.c2 = -m2 * l1 * r2 * sin(theta1 - theta2) * theta1_d * theta1_d;
  t.g2 = m2 * b.gravity_m_s2 * r2 * sin(theta2);
  return t;
}

// The shank's angular acceleration th2'' under the generalized torque Q2 at the thigh's th1''.
template <class T>
T shankAcceleration(const ShankTermsOf<T>& t, const T& q2, double theta1_dd) {
  return (q2 - t.m21 * theta1_dd - t.c2 - t.g2) / t.m22;
}

// The torque Q2 that gives the shank the acceleration th2'' (the computed-torque laws).
template <class T>
T shankTorque(const ShankTermsOf<T>& t, const T& theta2_dd, double theta1_dd) {
  return t.m21 * theta1_dd + t.m22 * theta2_dd + t.c2 + t.g2;
}

}  // namespace mrknee::controllers
