#include "biomech/controller_registry.h"

#include "controllers/fsm_law.h"
#include "controllers/plugin_law.h"
#include "controllers/tracking_laws.h"

namespace mrknee::biomech {

namespace {

using controllers::ControlLaw;
using controllers::InverseModel;
using controllers::NominalModel;

std::unique_ptr<ControlLaw> makeSosmc(const Scenario& s, const NominalModel& nominal, const InverseModel& inverse) {
  return std::make_unique<controllers::SosmcLaw>(s.controller.sosmc, nominal, inverse);
}
std::unique_ptr<ControlLaw> makeSmc(const Scenario& s, const NominalModel& nominal, const InverseModel& inverse) {
  return std::make_unique<controllers::SmcLaw>(s.controller.smc, nominal, inverse);
}
std::unique_ptr<ControlLaw> makePd(const Scenario& s, const NominalModel& nominal, const InverseModel& inverse) {
  return std::make_unique<controllers::PdLaw>(s.controller.pd, nominal, inverse);
}
std::unique_ptr<ControlLaw> makePdCt(const Scenario& s, const NominalModel& nominal, const InverseModel& inverse) {
  return std::make_unique<controllers::PdCtLaw>(s.controller.pd_ct, nominal, inverse);
}
std::unique_ptr<ControlLaw> makeImpedanceCt(const Scenario& s, const NominalModel& nominal,
                                            const InverseModel& inverse) {
  controllers::ImpedanceCtGains g = s.controller.impedance_ct;
  if (s.mode == Mode::Walk) g.release_pct = s.walk.thigh_release_start_pct;  // as the rig's thigh
  return std::make_unique<controllers::ImpedanceCtLaw>(g, nominal, inverse);
}
std::unique_ptr<ControlLaw> makeFsm(const Scenario& s, const NominalModel&, const InverseModel&) {
  return std::make_unique<controllers::FsmLaw>(s.controller.fsm);
}
// One instance of the plugin per run (controllers/include/mrknee_controller.h).
std::unique_ptr<ControlLaw> makePlugin(const Scenario& s, const NominalModel& nominal, const InverseModel& inverse) {
  return std::make_unique<controllers::ExternalLaw>(controllers::loadPlugin(pluginSetup(s)), nominal, inverse);
}
std::unique_ptr<ControlLaw> makeConstant(const Scenario& s, const NominalModel&, const InverseModel&) {
  return std::make_unique<controllers::ConstantCurrentLaw>(s.controller.constant_current_a);
}

}  // namespace

const std::vector<ControllerEntry>& controllerRegistry() {
  using O = ControllerOutput;
  static const std::vector<ControllerEntry> table{
      {"sosmc", O::Torque, true, "the seed's second-order sliding mode controller (eq. 16 to 19)", makeSosmc},
      {"smc", O::Torque, true, "first-order sliding mode with a boundary layer", makeSmc},
      {"pd", O::Torque, true, "PD on the shank angle error", makePd},
      {"pd-ct", O::Torque, true, "PD plus computed torque from the nominal model", makePdCt},
      {"impedance-ct", O::Torque, false, "the rig's control knee: a stiff stance impedance, swing as pd-ct", makeImpedanceCt},
      {"fsm", O::Current, true, "open-loop finite-state machine: a damping level per gait state", makeFsm},
      {"constant", O::Current, false, "a fixed coil current (passive runs)", makeConstant},
      // Torque: the plugin chooses per sample (a current is clamped, a torque inverted);
      // an ideal actuator applies only its torques.
      {"plugin", O::Torque, false, "a C shared library, controller.plugin.path (controllers/include/mrknee_controller.h)", makePlugin},
  };
  return table;
}

controllers::PluginSetup pluginSetup(const Scenario& s) {
  return {s.controller.plugin_path, s.controller.plugin_params, nominalModel(s), 1.0 / s.controller.rate_hz};
}

const ControllerEntry* findController(const std::string& name) {
  for (const ControllerEntry& e : controllerRegistry())
    if (name == e.name) return &e;
  return nullptr;
}

std::vector<std::string> controllerNames() {
  std::vector<std::string> names;
  for (const ControllerEntry& e : controllerRegistry()) names.emplace_back(e.name);
  return names;
}

std::vector<std::string> controllerNames(ControllerOutput output) {
  std::vector<std::string> names;
  for (const ControllerEntry& e : controllerRegistry())
    if (e.output == output) names.emplace_back(e.name);
  return names;
}

std::vector<std::string> comparedByDefault() {
  std::vector<std::string> names;
  for (const ControllerEntry& e : controllerRegistry())
    if (e.compared_by_default) names.emplace_back(e.name);
  return names;
}

}  // namespace mrknee::biomech
