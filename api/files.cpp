// The library API's file formats (api/mrknee.h): io/ behind the one door.
#include "api/mrknee.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"
#include "io/timeseries_columns.h"

namespace mrknee::api {

biomech::Scenario loadScenario(const std::string& path) { return io::loadScenario(path); }
void applySet(biomech::Scenario& s, const std::string& assignment, const std::string& origin) {
  io::applySet(s, assignment, origin);
}
std::string scenarioYaml(const biomech::Scenario& s) { return io::scenarioToYaml(s); }
std::string timeseriesCsv(const biomech::RunResult& r) { return io::timeseriesCsv(r); }

Timeseries timeseries(const biomech::RunResult& r) {
  io::TimeseriesTable t = io::timeseriesTable(r);
  return {std::move(t.names), std::move(t.numbers), std::move(t.gait_event)};
}
std::string metricsJson(const Simulation& sim) { return io::metricsJson(sim.scenario, sim.result); }
std::string runJson(const Simulation& sim) { return io::runJson(sim.result, sim.start_utc); }

}  // namespace mrknee::api
