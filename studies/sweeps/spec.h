// Sweep files (`mrknee sweep`): a base scenario, overrides, and one of grid,
// list or random, expanded into numbered conditions. Every swept key and value
// is checked against the scenario key table here, before anything runs.
#pragma once

#include <string>
#include <vector>

#include "biomech/scenario.h"
#include "biomech/scenario_keys.h"

namespace mrknee::sweeps {

struct SweepSpec {
  std::string file;               // the sweep file, as given ("" for text)
  std::string mode;               // grid | list | random
  biomech::Scenario base;         // the base scenario with the sweep's `set` applied
  std::vector<std::string> keys;  // the swept keys, in the file's order
  // conditions[id][k] is keys[k]'s value in condition id (in the key's unit).
  std::vector<std::vector<biomech::KeyValue>> conditions;
  // FNV-1a of the resolved base, the keys and every condition's values: two
  // shard directories hold parts of the same sweep exactly when these agree.
  std::string hash;
  // `bound: true`: each condition also computes its passivity bound (bound/bound.h;
  // bench mode), in results.csv's bound_* and efficiency columns.
  bool bound = false;
};

// A sweep of more conditions than this is refused unless allowed: a grid of a
// million conditions is a typo far more often than a plan (one file per
// condition in DIR/conditions/; at the 15 one-cycle bench conditions per second
// of one job, README "Speed", 100,000 are about two hours of a core).
inline constexpr size_t kLargeSweepConditions = 100000;

struct SweepLimits {
  size_t max_conditions = kLargeSweepConditions;
  // How the caller allows more, in its own words (the command line's flag, or
  // the Python argument), for the message.
  std::string how_to_allow = "--allow-large";
};

// Throws InputError naming file:line and key (with a did-you-mean for unknown
// keys) for anything wrong; the base path is relative to the sweep file.
SweepSpec loadSweep(const std::string& path, const SweepLimits& limits = {});
SweepSpec parseSweep(const std::string& text, const std::string& origin, const std::string& base_dir,
                     const SweepLimits& limits = {});

// Condition id's scenario (not yet validated). Throws InputError when a random
// draw falls outside its key's range: that condition alone is then invalid.
biomech::Scenario conditionScenario(const SweepSpec& spec, size_t id);

// DIR/sweep.yaml: the hash, the count, the keys and the resolved base scenario.
std::string resolvedSweepYaml(const SweepSpec& spec);

}  // namespace mrknee::sweeps
