// The library API's file formats (api/mrknee.h, api/files.h): io/ behind the one door.
#include "api/files.h"
#include "api/mrknee.h"
#include "io/metric_fields.h"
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

void writeFileAtomically(const std::string& path, const std::string& content) { io::writeFileAtomically(path, content); }
std::string freshRunDirectory(const std::string& base) { return io::freshRunDirectory(base); }
std::string utcNow() { return io::utcNow(); }
void writeRunDirectory(const std::string& dir, const biomech::Scenario& s, const biomech::RunResult& r,
                       const std::string& start_time_utc, bool overwrite, bool plots,
                       const std::vector<std::pair<std::string, std::string>>& extra_files) {
  io::writeRunDirectory(dir, s, r, start_time_utc, overwrite, plots, extra_files);
}
std::string locateKeyError(const std::string& path, const std::string& message) {
  return io::locateKeyError(path, message);
}

double metricValue(const biomech::Metrics& m, const std::string& name) { return m.*io::metricField(name).member; }
double walkFigure(const biomech::WalkSummary& g, const std::string& name) { return io::walkFigure(g, name); }
std::vector<std::string> compareWalkColumns() { return io::compareWalkColumns(); }

io::DamperRecord readDamperRecord(const std::string& path) { return io::readDamperRecord(path); }
std::string damperRecordCsv(const actuators::DamperMotion& m, const std::vector<double>& force_n) {
  return io::damperRecordCsv(m, force_n);
}
std::string runJson(const biomech::RunResult& r, const std::string& start_time_utc) { return io::runJson(r, start_time_utc); }

}  // namespace mrknee::api
