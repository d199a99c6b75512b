#include "controllers/tracking_laws.h"

#include <algorithm>
#include <cmath>

namespace mrknee::controllers {

namespace {
double sgn(double x) { return (x > 0.0) - (x < 0.0); }

struct Errors {
  double e, e_d;
};
Errors shankErrors(const Measurement& m) { return {m.shank_ref_rad - m.shank_rad(), m.shank_ref_d - m.shank_d()}; }

// M21 theta1'' + M22 a + C2 + G2 (+ the hip's acceleration): the torque that
// gives the shank acceleration a. A hip accelerating by (ax, ay) acts on the
// shank like gravity does: m2 r2 (ax cos theta2 + ay sin theta2), from the shank
// COM's acceleration projected on d(COM)/d(theta2) = r2 (cos theta2, sin theta2).
double inverseDynamics(const NominalModel& nominal, const Measurement& m, double shank_acc) {
  const ShankDynamicsTerms t = shankTerms(nominal, m.thigh_rad, m.shank_rad(), m.thigh_d);
  const double hip = nominal.shank_mass_kg * nominal.shank_com_m *
                     (m.hip_ax * std::cos(m.shank_rad()) + m.hip_ay * std::sin(m.shank_rad()));
  return shankTorque(t, shank_acc, m.thigh_dd) + hip;
}
}  // namespace

double SosmcLaw::torque(const Measurement& m, LawMemory& mem, ControlOutput& out) const {
  const auto [e, e_d] = shankErrors(m);
  const double s = g_.lambda_per_s * e + e_d;  // eq. 18
  out.sliding_surface = s;
  // Zero-order hold of sgn(S) over the coming period: the discrete integral.
  mem.sgn_integral_s += sgn(s) * m.dt_s;
  const double tau_eq =
      inverseDynamics(nominal_, m, g_.eps_rad_s2 * sgn(s) + g_.lambda_per_s * e_d + m.shank_ref_dd);  // eq. 17
  const double tau_dis = g_.mu1_nm_per_s * mem.sgn_integral_s + g_.mu2_nm * std::sqrt(std::abs(s)) * sgn(s);  // eq. 19
  return tau_eq + tau_dis;  // eq. 16
}

double SmcLaw::torque(const Measurement& m, LawMemory&, ControlOutput& out) const {
  const auto [e, e_d] = shankErrors(m);
  const double s = g_.lambda_per_s * e + e_d;
  out.sliding_surface = s;
  const double sat = std::clamp(s / g_.boundary_rad_s, -1.0, 1.0);
  return inverseDynamics(nominal_, m, g_.lambda_per_s * e_d + m.shank_ref_dd) + g_.k_nm * sat;
}

double PdLaw::torque(const Measurement& m, LawMemory&, ControlOutput&) const {
  const auto [e, e_d] = shankErrors(m);
  return g_.kp_nm_per_rad * e + g_.kd_nms_per_rad * e_d;
}

double PdCtLaw::torque(const Measurement& m, LawMemory&, ControlOutput&) const {
  const auto [e, e_d] = shankErrors(m);
  return inverseDynamics(nominal_, m, m.shank_ref_dd + g_.kp_per_s2 * e + g_.kd_per_s * e_d);
}

double ImpedanceCtLaw::torque(const Measurement& m, LawMemory& mem, ControlOutput&) const {
  // Stance from the pylon load, with hysteresis (fsm_state 1 = stance).
  const double load_bw = m.body_weight_n > 0 ? m.pylon_axial_n / m.body_weight_n : 0.0;
  if (mem.fsm_state == 0 && m.has_load && load_bw > g_.load_on_bw) {
    mem.fsm_state = 1;
    mem.stance_equilibrium_rad = std::max(0.0, m.knee_rad);  // where the knee landed
  } else if (mem.fsm_state == 1 && load_bw < g_.load_off_bw) {
    mem.fsm_state = 0;
  }
  if (mem.fsm_state == 1 && m.gait_percent < g_.release_pct) {
    // The spring's rest angle starts where the knee landed and relaxes toward full
    // extension at stance_relax_rad_s. Held at 0 from the landing, a knee that
    // landed at 11 deg got 190 N m of extension at once: at 1.8 m/s the body
    // bounced off the prosthesis (2.1 BW, a trip in every stride; docs/GAIT_RIG.md).
    mem.stance_equilibrium_rad = std::max(0.0, mem.stance_equilibrium_rad - g_.stance_relax_rad_s * m.dt_s);
    // Flexion (knee > 0) turns the shank back (theta2 below theta1): the torque
    // that resists it turns the shank forward, +theta2.
    return g_.stance_stiffness_nm_per_rad * (m.knee_rad - mem.stance_equilibrium_rad) +
           g_.stance_damping_nms_per_rad * m.knee_d;
  }
  const auto [e, e_d] = shankErrors(m);
  return inverseDynamics(nominal_, m, m.shank_ref_dd + g_.kp_per_s2 * e + g_.kd_per_s * e_d);
}

}  // namespace mrknee::controllers
