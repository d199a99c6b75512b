#include "controllers/laws.h"

#include <cmath>

namespace mrknee::controllers {

namespace {
double sgn(double x) { return (x > 0.0) - (x < 0.0); }
}  // namespace

ShankDynamicsTerms shankTerms(const NominalModel& m, double theta1, double theta2, double theta1_d) {
  const double m2 = m.shank_mass_kg, r2 = m.shank_com_m, l1 = m.thigh_length_m;
  ShankDynamicsTerms t;
  t.m22 = m.shank_inertia_kgm2 + m2 * r2 * r2;
  t.m21 = m2 * l1 * r2 * std::cos(theta1 - theta2);
  t.c2 = -m2 * l1 * r2 * std::sin(theta1 - theta2) * theta1_d * theta1_d;
  t.g2 = m2 * m.gravity_m_s2 * r2 * std::sin(theta2);
  return t;
}

ControlOutput ConstantCurrentLaw::compute(const Measurement&, LawMemory&) const {
  ControlOutput out;
  out.current_cmd_a = current_a_;
  return out;
}

double SosmcLaw::torque(const Measurement& m, LawMemory& mem) const {
  const double e = m.shank_ref_rad - m.shank_rad();
  const double e_d = m.shank_ref_d - m.shank_d();
  const double s = gains_.lambda_per_s * e + e_d;  // eq. 18
  // Zero-order hold of sgn(S) over the coming period: the discrete integral.
  mem.sgn_integral_s += sgn(s) * m.dt_s;
  const ShankDynamicsTerms t = shankTerms(nominal_, m.thigh_rad, m.shank_rad(), m.thigh_d);
  const double tau_eq = t.m21 * m.thigh_dd +
                        t.m22 * (gains_.eps_rad_s2 * sgn(s) + gains_.lambda_per_s * e_d + m.shank_ref_dd) +
                        t.c2 + t.g2;  // eq. 17
  const double tau_dis =
      gains_.mu1_nm_per_s * mem.sgn_integral_s + gains_.mu2_nm * std::sqrt(std::abs(s)) * sgn(s);  // eq. 19
  return tau_eq + tau_dis;  // eq. 16
}

ControlOutput SosmcLaw::compute(const Measurement& m, LawMemory& mem) const {
  return torqueToCurrent(nominal_, torque(m, mem), m.knee_rad, m.knee_d);
}

ControlOutput torqueToCurrent(const NominalModel& nominal, double torque_nm, double knee_rad, double knee_d) {
  const geometry::DamperKinematics k = geometry::damperKinematics(geometry::stationsOf(nominal.linkage), knee_rad);
  ControlOutput out;
  out.desired_torque_nm = torque_nm;
  // A damper force F resisting lengthening gives the shank the torque F * d
  // toward extension (theta2 increasing): F_d = tau_d / d.
  if (std::abs(k.moment_arm_m) < 1e-9) {
    out.saturated = torque_nm != 0.0;
    return out;
  }
  const double force = torque_nm / k.moment_arm_m;
  const double x_mm = 1e3 * (k.length_m - nominal.damper.ref_length_m);
  const double v_mm_s = 1e3 * k.moment_arm_m * knee_d;
  const actuators::InverseResult inv =
      actuators::sigmoidInverse(nominal.damper.law, force, x_mm, v_mm_s, nominal.damper.i_max_a);
  out.current_cmd_a = inv.current_a;
  out.saturated = !inv.reachable;
  return out;
}

}  // namespace mrknee::controllers
