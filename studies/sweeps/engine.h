// Running a sweep: its conditions on a pool of threads, each an independent
// biomech::run() (each builds its own Simbody system; nothing mutable is
// shared), each result written to its own file the moment it is done.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "studies/sweeps/results.h"
#include "studies/sweeps/spec.h"

namespace mrknee::sweeps {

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

// How a condition's scenario is checked and resolved before it runs: the
// library API gives api::prepareScenario (so a sweep runs the checks simulate
// runs, the stroke against the gait among them); empty: biomech::describe. An
// InputError from it makes the condition invalid.
using PrepareScenario = std::function<std::shared_ptr<const biomech::ModelDescription>(const biomech::Scenario&)>;

// How a condition's resolved model is run; empty: biomech::run(model). The
// library API gives one that runs an outside controller (Python's
// sweep(controller=), issue 26) with a fresh instance for each condition.
using RunModel = std::function<biomech::RunResult(std::shared_ptr<const biomech::ModelDescription>)>;

struct SweepRunOptions {
  std::string out_dir;
  int jobs = 0;  // 0: std::thread::hardware_concurrency()
  Shard shard;
  bool resume = false, keep_runs = false, plots = true;
  // Run at most this many conditions, then stop as a killed sweep would (tests).
  size_t max_conditions = SIZE_MAX;
  // Called after each condition that ran, from the worker thread that ran it,
  // one call at a time (serialised): conditions done so far, how many this
  // call runs (after --resume's skips), and whether this one was ok. An
  // exception thrown by it stops the sweep as a failure to write would
  // (the conditions already written stay, so --resume continues).
  std::function<void(size_t done, size_t total, bool ok)> progress;
  PrepareScenario prepare;
  RunModel run;
  // What `run` puts in place of the scenarios' controller.type ("" = nothing):
  // results.csv gets a column `controller` with it after the swept keys, and
  // the sweep_hash gets it too, so that a directory never mixes conditions of
  // two controllers (a resume or a merge with another refuses it).
  std::string controller;
};

struct SweepSummary {
  size_t in_shard = 0, skipped = 0, ran = 0;  // skipped: already done (--resume)
  size_t ok = 0, failed = 0, invalid = 0;     // over every finished condition of the shard (failed: fell too)
  size_t warned = 0;  // complete, but status stroke-limit or trips
  double wall_s = 0;
  std::vector<std::string> warnings;  // e.g. no gnuplot for the plots: not a failure
};

// Runs one condition; a bad combination or a failing simulation is recorded in
// the record, never thrown. `scenario` and `result` are filled for --keep-runs.
ConditionRecord runCondition(const SweepSpec& spec, size_t id, biomech::Scenario* scenario = nullptr,
                             biomech::RunResult* result = nullptr, const PrepareScenario& prepare = {},
                             const RunModel& run = {});
// Writes DIR/sweep.yaml, DIR/conditions/<id>.json, DIR/results.csv (and
// DIR/runs/, DIR/plots/). Throws InputError when DIR holds a different sweep.
SweepSummary runSweep(const SweepSpec& spec, const SweepRunOptions& o);

// The shard directories of one sweep (each an --out of runSweep) merged into the
// results.csv one unsharded run would have written, byte for byte, at out_file
// ("" = results.csv beside the first directory, in its parent). Paths that are
// not sweep directories are skipped, each told to `warn` at once. Throws InputError for
// shards of different sweeps or when conditions are missing (naming the first ids).
struct MergeSummary {
  size_t conditions = 0;
  std::string out_file;
};
MergeSummary mergeShards(const std::vector<std::string>& dirs, const std::string& out_file = "",
                         const std::function<void(const std::string&)>& warn = {});

}  // namespace mrknee::sweeps
