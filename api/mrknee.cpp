#include "api/mrknee.h"

#include "biomech/errors.h"
#include "cli/outputs.h"
#include "cli/scenario_yaml.h"

namespace mrknee::api {

PreparedScenario prepareScenario(const biomech::Scenario& input, const std::string& origin) {
  PreparedScenario p;
  biomech::validate(input);
  if (const std::string stroke = biomech::strokeCoverage(input); !stroke.empty()) {
    if (input.stroke_limit == "error") throw InputError(stroke);
    p.warnings.push_back(cli::locateKeyError(origin, stroke));
  }
  std::string warning;
  p.scenario = biomech::resolveDefaults(input, &warning);
  if (!warning.empty()) p.warnings.push_back(warning);
  return p;
}

Simulation simulate(const PreparedScenario& p) {
  Simulation sim{p.scenario, {}, cli::utcNow()};
  sim.result = biomech::run(p.scenario);
  return sim;
}

void saveRun(const Simulation& sim, const std::string& dir, bool overwrite, bool plots) {
  cli::writeRunDirectory(dir, sim.scenario, sim.result, sim.start_utc, overwrite, plots);
}

}  // namespace mrknee::api
