#include "controllers/laws.h"

#include <algorithm>
#include <cmath>

#include "actuators/bpnn.h"

namespace mrknee::controllers {

ShankBody shankBodyOf(const NominalModel& m) {
  return {m.thigh_length_m, m.shank_mass_kg, m.shank_com_m, m.shank_inertia_kgm2, m.gravity_m_s2};
}

ShankDynamicsTerms shankTerms(const NominalModel& m, double theta1, double theta2, double theta1_d) {
  return shankTermsOf(shankBodyOf(m), theta1, theta2, theta1_d);
}

ControlOutput ConstantCurrentLaw::compute(const Measurement&, LawMemory&) const {
  ControlOutput out;
  out.current_cmd_a = current_a_;
  return out;
}

ControlOutput ScheduleLaw::compute(const Measurement& m, LawMemory&) const {
  ControlOutput out;
  if (commands_.empty()) return out;
  const long k = std::clamp(std::lround(m.t_s / period_s_), 0L, static_cast<long>(commands_.size()) - 1);
  if (torque_)
    out.desired_torque_nm = commands_[k];
  else
    out.current_cmd_a = commands_[k];
  return out;
}

ControlOutput TorqueLaw::compute(const Measurement& m, LawMemory& mem) const {
  ControlOutput s;
  const double tau = torque(m, mem, s);
  ControlOutput out = torqueToCurrent(nominal_, inverse_, tau, m.knee_rad, m.knee_d, m.damper_state);
  out.sliding_surface = s.sliding_surface;
  return out;
}

ControlOutput torqueToCurrent(const NominalModel& nominal, double torque_nm, double knee_rad, double knee_d) {
  return torqueToCurrent(nominal, InverseModel{}, torque_nm, knee_rad, knee_d);
}

ControlOutput torqueToCurrent(const NominalModel& nominal, const InverseModel& inverse, double torque_nm,
                              double knee_rad, double knee_d, const actuators::BoucWenState& damper_state) {
  const geometry::DamperKinematics k = geometry::damperKinematics(geometry::stationsOf(nominal.linkage), knee_rad);
  ControlOutput out;
  out.desired_torque_nm = torque_nm;
  // A damper force F resisting lengthening gives the shank the torque F * d
  // toward extension (theta2 increasing): F_d = tau_d / d. At the toggle
  // (d = 0) no force gives any torque.
  if (std::abs(k.moment_arm_m) < 1e-9) {
    out.saturated = torque_nm != 0.0;
    return out;
  }
  const double force = torque_nm / k.moment_arm_m;
  const double x_mm = 1e3 * (k.length_m - nominal.damper.ref_length_m);
  const double v_mm_s = 1e3 * k.moment_arm_m * knee_d;
  const auto& d = nominal.damper;
  const actuators::InverseResult inv =
      inverse.bpnn ? actuators::bpnnInverse(*inverse.bpnn, d.law, force, x_mm, v_mm_s, d.i_max_a)
                   : actuators::damperInverse(d, force, x_mm, v_mm_s, damper_state);
  out.current_cmd_a = inv.current_a;
  out.saturated = !inv.reachable;
  return out;
}

}  // namespace mrknee::controllers
