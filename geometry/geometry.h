// geometry/: the hinge linkage of the knee (seed Fig. 4, eq. 3, 10, 11) as pure
// planar math. Stations are 2-D points in the sagittal plane, in metres, relative
// to the knee axis C: B on the knee link (thigh side) in the thigh frame, D on the
// shell (shank side) in the shank frame. Both frames have y along the segment,
// pointing up (from the distal end to the proximal joint), x forward.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace mrknee::geometry {

using Vec2 = Eigen::Vector2d;

// Linkage parameters as a designer gives them. With psi0 = 0 and the stations on
// the segment axes, psi = angle BCD equals the knee flexion (the seed's eq. 3).
struct LinkageParams {
  double l_cb_m = 0.045;   // |CB|, seed section 2.1 (45 mm)
  double l_cd_m = 0.240;   // |CD|, seed section 2.1 (240 mm)
  double psi0_rad = 0.0;   // angle BCD at full extension; the seed takes 0
  // General stations for variants; when set they replace the three values above.
  bool use_stations = false;
  Vec2 b_thigh_m = Vec2::Zero();
  Vec2 d_shank_m = Vec2::Zero();
};

// Station of B in the thigh frame and D in the shank frame, relative to C.
struct Stations {
  Vec2 b_thigh;
  Vec2 d_shank;
};

Stations stationsOf(const LinkageParams& p);

// Closed-form damper kinematics as functions of the knee flexion phi (rad,
// positive flexed; the shank rotates by -phi relative to the thigh).
struct DamperKinematics {
  double length_m;      // |BD|
  double moment_arm_m;  // dl/dphi: a damper force F resisting lengthening gives
                        // the shank a torque F * moment_arm toward extension
};

DamperKinematics damperKinematics(const Stations& s, double phi_rad);

// The same as a template of the scalar type (the bound differentiates it): D in
// the thigh frame, where the shank frame is the thigh frame rotated by -phi;
// l = |BD| and dl/dphi = BD . dD/dphi / l. No check of l > 0 (damperKinematics does it).
template <class T>
void damperLengthAndArm(const Stations& s, const T& phi_rad, T& length_m, T& moment_arm_m) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T c = cos(phi_rad), sn = sin(phi_rad);
  const T dx = c * s.d_shank.x() + sn * s.d_shank.y(), dy = -sn * s.d_shank.x() + c * s.d_shank.y();
  const T ddx = -sn * s.d_shank.x() + c * s.d_shank.y(), ddy = -c * s.d_shank.x() - sn * s.d_shank.y();
  const T bx = dx - s.b_thigh.x(), by = dy - s.b_thigh.y();
  length_m = sqrt(bx * bx + by * by);
  moment_arm_m = (bx * ddx + by * ddy) / length_m;
}

// The law of cosines (seed eq. 3 with psi = phi + psi0) and d = lCD lCB sin(psi)/l
// (seed eq. 11 with lCD lCB in place of its l1 l2), for checking the general form.
double damperLengthCosineLaw(const LinkageParams& p, double phi_rad);
double momentArmCosineLaw(const LinkageParams& p, double phi_rad);

}  // namespace mrknee::geometry
