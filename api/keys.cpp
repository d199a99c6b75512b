// The library API's words (api/keys.h): biomech/'s key table and controller registry behind the one door.
#include "api/keys.h"

#include "biomech/controller_registry.h"
#include "biomech/simbody_build.h"

namespace mrknee::api {

const std::vector<biomech::KeyDef>& scenarioKeys() { return biomech::scenarioKeys(); }
const biomech::KeyDef* findKey(const std::string& key) { return biomech::findKey(key); }
std::string closestKey(const std::string& key) { return biomech::closestKey(key); }
std::string closestChoice(const std::string& word, const std::vector<std::string>& choices) {
  return biomech::closestChoice(word, choices);
}
std::string formatValue(const biomech::KeyValue& v) { return biomech::formatValue(v); }

std::vector<std::string> controllerNames() { return biomech::controllerNames(); }
std::vector<std::string> comparedByDefault() { return biomech::comparedByDefault(); }
bool isController(const std::string& name) { return biomech::findController(name) != nullptr; }

std::string modeName(biomech::Mode m) { return biomech::modeName(m); }
std::string describeFailure(const biomech::FailureEvent& e) { return biomech::describeFailure(e); }

std::string simbodyBuild() { return biomech::simbodyBuild(); }

}  // namespace mrknee::api
