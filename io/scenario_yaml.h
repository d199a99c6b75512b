// Scenario files: YAML in, YAML out, through the key table of biomech/.
#pragma once

#include <string>

#include "biomech/scenario.h"

namespace mrknee::io {

// Reads a scenario file over the defaults. Throws InputError naming the file,
// line and key for unknown keys, wrong types and values out of range.
biomech::Scenario loadScenario(const std::string& path);
// Applies one --set key=value (value in YAML syntax) over the scenario; errors
// read "ORIGIN: key K: ..." ("key K: ..." when origin is "", as from Python).
void applySet(biomech::Scenario& s, const std::string& assignment, const std::string& origin = "--set");
// Applies YAML text (for tests and --set); `origin` names it in errors.
void applyYaml(biomech::Scenario& s, const std::string& yaml_text, const std::string& origin);
// Where a dotted key is written in a scenario file: "file:line: " or "" when the
// file does not set it. For messages about combinations of keys.
std::string keyLocation(const std::string& path, const std::string& key);
// An InputError of the form "key K: ..." gets the place of K in the file.
std::string locateKeyError(const std::string& path, const std::string& message);

// The fully resolved scenario, every key included, with the program version.
std::string scenarioToYaml(const biomech::Scenario& s);

}  // namespace mrknee::io
