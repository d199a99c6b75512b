// Scenario files: YAML in, YAML out, through the key table of biomech/.
#pragma once

#include <string>

#include "biomech/scenario.h"

namespace mrknee::cli {

// Reads a scenario file over the defaults. Throws InputError naming the file,
// line and key for unknown keys, wrong types and values out of range.
biomech::Scenario loadScenario(const std::string& path);
// Applies one --set key=value (value in YAML syntax) over the scenario.
void applySet(biomech::Scenario& s, const std::string& assignment);
// Applies YAML text (for tests and --set); `origin` names it in errors.
void applyYaml(biomech::Scenario& s, const std::string& yaml_text, const std::string& origin);
// The fully resolved scenario, every key included, with the program version.
std::string scenarioToYaml(const biomech::Scenario& s);

}  // namespace mrknee::cli
