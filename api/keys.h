// The library API's words (docs/ARCHITECTURE.md, "Layers"): the scenario keys
// with their help, the list of control laws, the names of modes and knee events
// and the Simbody build, as the command line and the Python module offer them
// (`mrknee scenario keys`, --controllers, --version; Python's Scenario mapping). The key table's own
// type (biomech::KeyDef: name, unit, range, help, its get and set) is the
// honest interface, so it is exposed as is.
#pragma once

#include <string>
#include <vector>

#include "biomech/scenario.h"
#include "biomech/scenario_keys.h"
#include "biomech/walk_failures.h"

namespace mrknee::api {

// Every scenario key, in the table's order (biomech/scenario_keys.cpp).
const std::vector<biomech::KeyDef>& scenarioKeys();
// The key of that name, or null.
const biomech::KeyDef* findKey(const std::string& key);
// The key nearest a misspelt one ("" when none is near): the "did you mean" of the messages.
std::string closestKey(const std::string& key);
// The same among other choices (controller names).
std::string closestChoice(const std::string& word, const std::vector<std::string>& choices);
// A key's value as scenario.yaml writes it.
std::string formatValue(const biomech::KeyValue& v);

// The control laws of controller.type (biomech/controller_registry.h), compare's
// default list, and whether a name is one of them.
std::vector<std::string> controllerNames();
std::vector<std::string> comparedByDefault();
bool isController(const std::string& name);

// A mode's name (bench, swing, walk) and a walk's knee event in words, as the summaries print them.
std::string modeName(biomech::Mode m);
std::string describeFailure(const biomech::FailureEvent& e);

// Which Simbody the program runs on (Debian's or the Release build), for --version.
std::string simbodyBuild();

}  // namespace mrknee::api
