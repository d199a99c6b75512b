// mrknee's library API: what the command line and the Python module both call.
//
// Contracts:
// - Bad input (an unknown key, a value out of its range, a file that cannot be
//   read) throws biomech::InputError whose text names the key (and for a file,
//   its path and line); nothing is written.
// - prepareScenario() is the one place a scenario is checked and resolved
//   (validated, its stroke checked against the gait, its mode's defaults filled
//   in); simulate() runs a prepared scenario.
// - A simulation that fails (a fall, a stroke limit as an error, divergence)
//   does not throw: the Simulation comes back with result.complete false and
//   the time series up to the failure.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "biomech/run.h"
#include "biomech/scenario.h"

namespace mrknee::api {

struct PreparedScenario {
  biomech::Scenario scenario;         // resolved: what the run uses and scenario.yaml records
  std::vector<std::string> warnings;  // e.g. a stroke too short for the gait (when stroke limits are not errors)
  // The resolved description simulate() runs (its scenario is `scenario`); null
  // in a PreparedScenario built by hand, which simulate() then resolves itself.
  std::shared_ptr<const biomech::ModelDescription> model;
};

// `origin` names the scenario's file for the messages ("" when built in code).
PreparedScenario prepareScenario(const biomech::Scenario& s, const std::string& origin = "");

struct Simulation {
  biomech::Scenario scenario;  // resolved
  biomech::RunResult result;
  std::string start_utc;  // run.json's start time
};

Simulation simulate(const PreparedScenario& p);

// The run directory the command line writes (timeseries.csv, metrics.json,
// run.json, scenario.yaml, motion.mot, plots/), all at once.
void saveRun(const Simulation& sim, const std::string& dir, bool overwrite, bool plots = true);

}  // namespace mrknee::api
