// The one controller table (biomech/controller_registry.h): every place that
// lists the laws reads it, and each row's factory makes the law it names.
#include <gtest/gtest.h>

#include <cmath>

#include "base/errors.h"
#include "biomech/controller_registry.h"
#include "biomech/knee_model.h"
#include "biomech/scenario_keys.h"
#include "cli/compare.h"

namespace mrknee {
namespace {

// A scenario of the law `name`; plugin's the example SOSMC (examples/plugin/sosmc.c), a torque law.
biomech::Scenario withController(const std::string& name) {
  biomech::Scenario s;
  s.controller.type = name;
  if (name == "plugin") s.controller.plugin_path = MRKNEE_SOSMC_PLUGIN;
  return s;
}

TEST(ControllerRegistry, IsTheScenarioKeysChoices) {
  const biomech::KeyDef* key = biomech::findKey("controller.type");
  ASSERT_NE(key, nullptr);
  EXPECT_EQ(key->choices, biomech::controllerNames());
  EXPECT_EQ(key->choices,
            (std::vector<std::string>{"sosmc", "smc", "pd", "pd-ct", "impedance-ct", "fsm", "constant", "plugin"}));
  EXPECT_EQ(cli::CompareOptions{}.controllers, (std::vector<std::string>{"sosmc", "smc", "pd", "pd-ct", "fsm"}));
  EXPECT_EQ(biomech::findController("nonsense"), nullptr);
}

TEST(ControllerRegistry, EachFactoryMakesALawOfItsOutput) {
  for (const biomech::ControllerEntry& e : biomech::controllerRegistry()) {
    SCOPED_TRACE(e.name);
    EXPECT_FALSE(std::string(e.description).empty());
    const biomech::Scenario s = withController(e.name);
    const auto law = biomech::makeControlLaw(s, controllers::InverseModel{});
    ASSERT_NE(law, nullptr);
    // A torque law wants a torque at some instant; a current law never does.
    controllers::Measurement m;
    m.dt_s = 1e-3;
    m.knee_rad = 0.3, m.knee_d = 1.0, m.thigh_rad = 0.2, m.shank_ref_rad = 0.0;
    controllers::LawMemory mem;
    const controllers::ControlOutput out = law->compute(m, mem);
    EXPECT_EQ(e.output == biomech::ControllerOutput::Torque, !std::isnan(out.desired_torque_nm));
  }
}

TEST(ControllerRegistry, AnIdealActuatorRefusesEveryCurrentLaw) {
  for (const std::string& name : biomech::controllerNames(biomech::ControllerOutput::Current)) {
    biomech::Scenario s = withController(name);
    s.controller.actuator = biomech::Actuator::IdealTorque;
    EXPECT_THROW(biomech::validate(s), InputError) << name;
  }
  for (const std::string& name : biomech::controllerNames(biomech::ControllerOutput::Torque)) {
    biomech::Scenario s = withController(name);
    s.controller.actuator = biomech::Actuator::IdealTorque;
    EXPECT_NO_THROW(biomech::validate(s)) << name;
  }
}

}  // namespace
}  // namespace mrknee
