// `mrknee sweep` and `mrknee merge`: the options, the progress and the summary
// lines; the sweep itself is studies/sweeps/engine.h (through api::sweep).
#pragma once

#include <string>
#include <vector>

namespace mrknee::cli {

struct SweepOptions {
  std::string sweep_file, shard, out_dir;  // out_dir "" = runs/sweep-<file stem>
  int jobs = 0;
  bool resume = false, force = false, keep_runs = false, quiet = false, no_plots = false;
  bool allow_large = false;  // more than sweeps::kLargeSweepConditions conditions
};
// Exit status: 0 every condition ok, 2 bad input, 3 some condition failed or was invalid.
int sweepCommand(const SweepOptions& o);

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_file;  // "" = results.csv beside the first directory (its parent's)
  bool quiet = false;
};
// Exit status: 0, or 2 for shards of different sweeps or missing conditions.
int mergeCommand(const MergeOptions& o);

}  // namespace mrknee::cli
