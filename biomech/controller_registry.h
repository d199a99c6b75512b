// The one list of control laws (docs/ARCHITECTURE.md, "Where each concept
// lives"): the scenario key's choices, the check that an ideal actuator gets a
// torque law, compare's default set, the program's help and the factory all
// read this table, so a new law is one row here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "biomech/scenario.h"
#include "controllers/laws.h"
#include "controllers/plugin_law.h"

namespace mrknee::biomech {

// What a law's output drives: a wanted knee torque (which the inverse turns
// into a current, or an ideal actuator applies), or the coil current itself.
enum class ControllerOutput { Torque, Current };

struct ControllerEntry {
  const char* name;  // controller.type's word
  ControllerOutput output;
  bool compared_by_default;  // in `mrknee compare`'s default set
  const char* description;   // one line
  std::unique_ptr<controllers::ControlLaw> (*make)(const Scenario& s, const controllers::NominalModel& nominal,
                                                   const controllers::InverseModel& inverse);
};

// In the order the help lists them.
const std::vector<ControllerEntry>& controllerRegistry();
// The row of `name`, or null.
const ControllerEntry* findController(const std::string& name);
std::vector<std::string> controllerNames();
std::vector<std::string> controllerNames(ControllerOutput output);
std::vector<std::string> comparedByDefault();

// What controller.type plugin loads: the scenario's path and params, its nominal model and period.
controllers::PluginSetup pluginSetup(const Scenario& s);

}  // namespace mrknee::biomech
