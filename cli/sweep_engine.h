// Running a sweep: its conditions on a pool of threads, each an independent
// biomech::run() (each builds its own Simbody system; nothing mutable is
// shared), each result written to its own file the moment it is done.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/sweep_results.h"
#include "cli/sweep_spec.h"

namespace mrknee::cli {

// Shard K of N (1-based on the command line) runs the conditions with id % N == K - 1.
struct Shard {
  size_t index = 0, count = 1;  // index 0-based
  bool contains(size_t id) const { return id % count == index; }
};
Shard parseShard(const std::string& k_of_n);  // "K/N"; InputError when malformed
// From a Slurm job array when SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT are
// both set: index = (ID - SLURM_ARRAY_TASK_MIN) / SLURM_ARRAY_TASK_STEP (MIN 0 and
// STEP 1 when unset), so --array=0-9 and --array=1-10 both give shards 0..9.
std::optional<Shard> shardFromSlurm();

struct SweepRunOptions {
  std::string out_dir;
  int jobs = 0;  // 0: std::thread::hardware_concurrency()
  Shard shard;
  bool resume = false, keep_runs = false, quiet = false, plots = true;
  // Run at most this many conditions, then stop as a killed sweep would (tests).
  size_t max_conditions = SIZE_MAX;
};

struct SweepSummary {
  size_t in_shard = 0, skipped = 0, ran = 0;  // skipped: already done (--resume)
  size_t ok = 0, failed = 0, invalid = 0;     // over every finished condition of the shard
  size_t warned = 0;  // complete, but status stroke-limit or trips
  double wall_s = 0;
};

// Runs one condition; a bad combination or a failing simulation is recorded in
// the record, never thrown. `scenario` and `result` are filled for --keep-runs.
ConditionRecord runCondition(const SweepSpec& spec, size_t id, biomech::Scenario* scenario = nullptr,
                             biomech::RunResult* result = nullptr);
// Writes DIR/sweep.yaml, DIR/conditions/<id>.json, DIR/results.csv (and
// DIR/runs/, DIR/plots/). Throws InputError when DIR holds a different sweep.
SweepSummary runSweep(const SweepSpec& spec, const SweepRunOptions& o);

struct SweepOptions {
  std::string sweep_file, shard, out_dir;  // out_dir "" = runs/sweep-<file stem>
  int jobs = 0;
  bool resume = false, force = false, keep_runs = false, quiet = false, no_plots = false;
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
