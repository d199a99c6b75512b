// `mrknee bound [SCENARIO.yaml] [--set ...] [--out DIR]`: the passivity bound of
// a bench scenario (bound/bound.h), written as a run directory (the optimal
// schedule replayed through the Simbody plant: timeseries.csv, metrics.json,
// plots/) plus bound.json, the optimiser's report and every controller's cost
// and efficiency against the bound.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "api/mrknee.h"

namespace CLI {
class App;
}

namespace mrknee::cli {

void addBoundCommand(CLI::App& app, std::function<int()>& action);

// bound.json: the bound, the optimiser's report, each controller's cost and efficiency.
std::string boundJson(const bound::BoundResult& b);
// The bound directory's scenario.yaml: the resolved scenario under a comment that says how to rerun the bound.
std::string boundScenarioYaml(const biomech::Scenario& resolved);
// run.json of a bound: the replay's, with the bound's wall times (kept out of bound.json).
std::string boundRunJson(const bound::BoundResult& b, const std::string& start_time_utc);
// The table `mrknee bound` prints.
std::string boundTable(const bound::BoundResult& b);
// A controller's efficiency: the bound's cost over its own (1 = as good as any schedule can be).
double efficiency(double bound_cost, double controller_cost);

}  // namespace mrknee::cli
