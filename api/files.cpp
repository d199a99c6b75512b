// The library API's file formats (api/mrknee.h): io/ behind the one door.
#include "api/mrknee.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"

namespace mrknee::api {

biomech::Scenario loadScenario(const std::string& path) { return io::loadScenario(path); }
void applySet(biomech::Scenario& s, const std::string& assignment) { io::applySet(s, assignment); }
std::string scenarioYaml(const biomech::Scenario& s) { return io::scenarioToYaml(s); }
std::string timeseriesCsv(const biomech::RunResult& r) { return io::timeseriesCsv(r); }
std::string metricsJson(const Simulation& sim) { return io::metricsJson(sim.scenario, sim.result); }
std::string runJson(const Simulation& sim) { return io::runJson(sim.result, sim.start_utc); }

}  // namespace mrknee::api
