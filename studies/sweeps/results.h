// What a sweep keeps: one DIR/conditions/<id>.json per finished condition, and
// DIR/results.csv rebuilt from those files alone, so the table does not depend
// on scheduling, interruptions or how the conditions were split into shards.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "biomech/run.h"
#include "biomech/scenario_keys.h"

namespace mrknee::sweeps {

// The metric columns of results.csv: every flat number metrics.json can hold,
// under its name there, in a fixed order (walk metrics empty when not walking).
const std::vector<std::string>& sweepMetricColumns();
// The values of those columns for one run, read from metricsJson() itself so
// that the names and numbers cannot drift apart. nullopt = absent or null.
std::vector<std::optional<double>> sweepMetricValues(const biomech::Scenario& s, const biomech::RunResult& r);

struct ConditionRecord {
  size_t id = 0;
  std::string status;  // ok | stroke-limit | trips | fell | failed | invalid
  std::string error;
  std::vector<std::string> keys;
  std::vector<biomech::KeyValue> values;
  // By sweepMetricColumns(); empty for failed and invalid. A walk that fell keeps
  // the figures of the strides it completed (the window's aggregates empty).
  std::vector<std::optional<double>> metrics;
};

nlohmann::ordered_json conditionJson(const ConditionRecord& c, const std::string& sweep_hash);
// Throws std::runtime_error for a file that is not a condition of this sweep.
ConditionRecord conditionFromJson(const nlohmann::ordered_json& j, const std::string& sweep_hash);

std::string conditionPath(const std::string& dir, size_t id);
// The conditions of DIR/conditions/ (unreadable files are skipped: they are rerun).
std::map<size_t, ConditionRecord> readConditions(const std::string& dir, const std::string& sweep_hash);

// condition, the swept keys, the metrics, status, error; rows in id order.
std::string resultsCsv(const std::vector<std::string>& keys, const std::map<size_t, ConditionRecord>& rows);

}  // namespace mrknee::sweeps
