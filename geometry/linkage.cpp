#include "geometry/geometry.h"

#include <cmath>
#include <stdexcept>

namespace mrknee::geometry {

Stations stationsOf(const LinkageParams& p) {
  if (p.use_stations) return {p.b_thigh_m, p.d_shank_m};
  // D below C on the shank axis; B below C on the thigh axis rotated forward by
  // psi0, so that flexing the knee (the shank turning backward) opens angle BCD
  // from psi0: psi = phi + psi0.
  return {Vec2(p.l_cb_m * std::sin(p.psi0_rad), -p.l_cb_m * std::cos(p.psi0_rad)),
          Vec2(0.0, -p.l_cd_m)};
}

DamperKinematics damperKinematics(const Stations& s, double phi_rad) {
  // D in the thigh frame: the shank frame is the thigh frame rotated by -phi.
  const double c = std::cos(phi_rad), sn = std::sin(phi_rad);
  const Vec2 d(c * s.d_shank.x() + sn * s.d_shank.y(), -sn * s.d_shank.x() + c * s.d_shank.y());
  const Vec2 dd(-sn * s.d_shank.x() + c * s.d_shank.y(), -c * s.d_shank.x() - sn * s.d_shank.y());
  const Vec2 bd = d - s.b_thigh;
  const double l = bd.norm();
  if (!(l > 0.0)) throw std::domain_error("damper length is zero: stations B and D coincide");
  return {l, bd.dot(dd) / l};
}

double damperLengthCosineLaw(const LinkageParams& p, double phi_rad) {
  const double psi = phi_rad + p.psi0_rad;
  return std::sqrt(p.l_cd_m * p.l_cd_m + p.l_cb_m * p.l_cb_m -
                   2.0 * p.l_cd_m * p.l_cb_m * std::cos(psi));
}

double momentArmCosineLaw(const LinkageParams& p, double phi_rad) {
  const double psi = phi_rad + p.psi0_rad;
  return p.l_cd_m * p.l_cb_m * std::sin(psi) / damperLengthCosineLaw(p, phi_rad);
}

}  // namespace mrknee::geometry
