#include "biomech/scenario.h"

#include <cmath>
#include <sstream>

#include "biomech/errors.h"

namespace mrknee::biomech {

namespace {
void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw InputError("key " + key + ": " + what);
}
}  // namespace

void validate(const Scenario& s) {
  require(s.sim.eval_cycles <= s.sim.cycles, "sim.eval_cycles", "cannot exceed sim.cycles");
  const geometry::Stations st = geometry::stationsOf(s.linkage);
  if (!s.linkage.use_stations) {
    require(s.linkage.l_cb_m < s.linkage.l_cd_m, "linkage.l_cb_mm", "must be shorter than linkage.l_cd_mm");
  }
  require((st.d_shank - st.b_thigh).norm() > 1e-6 || std::abs(s.linkage.psi0_rad) > 1e-9, "linkage.b_mm",
          "stations B and D coincide at full extension");
  require(s.knee_stops.extension_rad < s.knee_stops.flexion_rad, "knee.extension_stop_deg",
          "must be below knee.flexion_stop_deg");
  const auto& d = s.damper;
  require(d.length_min_m < d.length_max_m, "damper.length_min_mm", "must be below damper.length_max_mm");
  require(d.initial_current_a <= d.i_max_a, "damper.initial_current_a", "must not exceed damper.i_max_a");
  require(s.controller.constant_current_a <= d.i_max_a, "controller.constant.current_a",
          "must not exceed damper.i_max_a");
  require(!(s.controller.type == "fsm" || s.controller.type == "constant") || s.controller.actuator == "mr-damper",
          "controller.actuator", "ideal-torque needs a torque law (sosmc, smc, pd, pd-ct), not " + s.controller.type);
  // A sampled controller needs the integrator to stop at every sample; far above
  // the dynamics' bandwidth nothing is gained and the run only slows.
  require(s.controller.rate_hz * s.gait.cycle_s >= 10, "controller.rate_hz", "fewer than 10 samples per gait cycle");
}

controllers::NominalModel nominalModel(const Scenario& s) {
  controllers::NominalModel m;
  m.thigh_length_m = s.thigh.length_m * s.nominal.thigh_length;
  m.shank_mass_kg = s.shank.mass_kg * s.nominal.shank_mass;
  m.shank_com_m = s.shank.com_m * s.nominal.shank_com;
  m.shank_inertia_kgm2 = s.shank.inertia_kgm2 * s.nominal.shank_inertia;
  m.gravity_m_s2 = s.gravity_m_s2;
  m.linkage = s.linkage;
  m.damper = s.damper;
  const double f = s.nominal.damper_force;
  auto& law = m.damper.law;
  law.c0_ns_per_mm *= f;
  law.b1_n_per_a *= f;
  law.c1_n *= f;
  law.b2_n_per_a *= f;
  law.c2_n *= f;
  law.a_s_per_mm *= s.nominal.damper_a;
  law.k_per_s *= s.nominal.damper_k;
  m.damper.tau_s *= s.nominal.damper_tau;
  return m;
}

}  // namespace mrknee::biomech
