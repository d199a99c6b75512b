#include "studies/sweeps/engine.h"

#include "bound/bound.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>

#include "base/errors.h"
#include "base/parallel.h"
#include "biomech/run.h"
#include "io/outputs.h"
#include "studies/sweeps/plots.h"

namespace mrknee::sweeps {

namespace fs = std::filesystem;
using io::writeFileAtomically;
using io::writeRunDirectory;

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t used1 = 0, used2 = 0;
      const long k = std::stol(text.substr(0, slash), &used1), n = std::stol(text.substr(slash + 1), &used2);
      if (used1 == slash && used2 == text.size() - slash - 1 && n >= 1 && k >= 1 && k <= n)
        return {static_cast<size_t>(k - 1), static_cast<size_t>(n)};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--shard " + text + ": expected K/N with 1 <= K <= N (e.g. 2/4)");
}

std::optional<Shard> shardFromSlurm() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  const char* step = std::getenv("SLURM_ARRAY_TASK_STEP");
  const long i = std::atol(id), n = std::atol(count), lo = min ? std::atol(min) : 0, st = step ? std::max(1L, std::atol(step)) : 1;
  const long index = (i - lo) / st;
  if (n < 1 || index < 0 || index >= n)
    throw InputError(fmt::format("SLURM_ARRAY_TASK_ID {} (min {}, step {}) is not a task of an array of {}", i, lo, st, n));
  return Shard{static_cast<size_t>(index), static_cast<size_t>(n)};
}

namespace {
// The bound's columns of a complete condition (a scenario the bound cannot take,
// e.g. walking, leaves them empty and says why in the error column).
void setBoundColumns(ConditionRecord& c, const biomech::Scenario& s, const biomech::RunResult& r) {
  const auto& cols = sweepMetricColumns();
  auto set = [&](const char* name, double v) {
    const size_t i = std::find(cols.begin(), cols.end(), name) - cols.begin();
    if (i < c.metrics.size() && std::isfinite(v)) c.metrics[i] = v;
  };
  try {
    const bound::BoundResult b = bound::computeBound(s);
    const double own = bound::costOfRun(s, r);
    set("cost_deg2_s", own);
    set("bound_cost_deg2_s", b.replay_cost);
    set("bound_rms_error_deg", b.replay.metrics.rms_error_deg);
    set("bound_swing_rms_error_deg", b.replay.metrics.swing_rms_error_deg);
    set("bound_max_pos_error_deg", b.replay.metrics.max_pos_error_deg);
    set("bound_max_neg_error_deg", b.replay.metrics.max_neg_error_deg);
    set("efficiency", own > 0 ? b.replay_cost / own : NAN);
  } catch (const InputError& e) {
    c.error = std::string("bound: ") + e.what();
  }
}
}  // namespace

ConditionRecord runCondition(const SweepSpec& spec, size_t id, biomech::Scenario* scenario, biomech::RunResult* result,
                             const PrepareScenario& prepare, const RunModel& run) {
  ConditionRecord c{id, "ok", "", spec.keys, spec.conditions.at(id), {}};
  try {
    biomech::Scenario s = conditionScenario(spec, id);
    const auto model = prepare ? prepare(s) : biomech::describe(s);  // the gait resolved once
    s = model->scenario;
    biomech::RunResult r = run ? run(model) : biomech::run(model);
    if (r.complete) {
      c.metrics = sweepMetricValues(s, r);
      // A complete run that hit the stroke end or tripped has metrics, but not of
      // the motion asked for: its status says so, as simulate's summary does.
      const size_t trips = r.gait ? r.gait->mean.trips : r.walk ? r.walk->trips.size() : 0;
      if (!r.stroke_events.empty())
        c.status = "stroke-limit", c.error = fmt::format("{} stroke limit events", r.stroke_events.size());
      else if (trips > 0)
        c.status = "trips", c.error = fmt::format("{} trips", trips);
      if (spec.bound) setBoundColumns(c, s, r);
    } else if (const biomech::FailureEvent* f = r.gait ? r.gait->fall() : nullptr) {
      // A fall is the walk's outcome: the row keeps the figures of the strides it
      // completed, the fall's time and (in the error) its knee cause.
      c.status = "fell", c.error = biomech::describeFailure(*f);
      c.metrics = sweepMetricValues(s, r);
    } else c = {id, "failed", "simulation failed " + r.failure, spec.keys, spec.conditions[id], {}};
    if (scenario) *scenario = s;
    if (result) *result = std::move(r);
  } catch (const InputError& e) {
    c.status = "invalid", c.error = e.what();
  } catch (const std::invalid_argument& e) {  // the libraries' own checks (gait names, ...)
    c.status = "invalid", c.error = e.what();
  } catch (const std::exception& e) {
    c.status = "failed", c.error = e.what();
  }
  return c;
}

namespace {
// The sweep as its files record it when an outside controller runs every
// condition (SweepRunOptions::controller): its name one more column, a value
// of every condition, and part of the hash.
SweepSpec withControllerColumn(const SweepSpec& spec, const std::string& controller) {
  SweepSpec files = spec;
  files.hash += " with " + controller;
  files.keys.push_back("controller");
  for (auto& values : files.conditions) values.push_back(controller);
  return files;
}

// A fall counts as a failure (exit status 3), as it did before it had a status of its own.
bool failedStatus(const std::string& status) { return status == "failed" || status == "fell"; }

std::string storedHash(const fs::path& sweep_yaml) {
  try {
    return YAML::LoadFile(sweep_yaml.string())["sweep_hash"].as<std::string>();
  } catch (const YAML::Exception&) {
    return "";
  }
}
}  // namespace

SweepSummary runSweep(const SweepSpec& spec, const SweepRunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(o.out_dir);
  const std::optional<SweepSpec> with_controller =
      o.controller.empty() ? std::nullopt : std::optional<SweepSpec>(withControllerColumn(spec, o.controller));
  const SweepSpec& files = with_controller ? *with_controller : spec;  // what the files say; `spec` is what runs
  fs::create_directories(dir / "conditions");
  // A directory is one sweep's: resuming or overwriting another's would mix them.
  if (fs::exists(dir / "sweep.yaml") && storedHash(dir / "sweep.yaml") != files.hash)
    throw InputError(o.out_dir + ": holds the results of a different sweep (sweep.yaml's sweep_hash is not " + files.hash +
                     "); choose another --out or remove it");
  // sweep.yaml (the resolved base scenario, about 4 % of a 16-condition one-cycle sweep's instructions) is
  // written by the calling thread while the other workers start on their first conditions; no condition
  // file is written before it, so a directory with results always says whose they are.
  std::promise<void> yaml_written;
  std::shared_future<void> yaml_ready = yaml_written.get_future().share();
  auto write_yaml = [&] { writeFileAtomically((dir / "sweep.yaml").string(), resolvedSweepYaml(files)); };

  SweepSummary sum;
  const auto done = o.resume ? readConditions(o.out_dir, files.hash) : std::map<size_t, ConditionRecord>{};
  std::vector<size_t> todo;
  for (size_t id = 0; id < spec.conditions.size(); ++id) {
    if (!o.shard.contains(id)) continue;
    ++sum.in_shard;
    if (done.count(id)) ++sum.skipped;
    else todo.push_back(id);
  }
  const size_t limit = std::min(todo.size(), o.max_conditions);
  size_t finished = 0;
  std::mutex progress_mutex;
  // A failure to write a file stops the sweep (a failing condition does not).
  parallelFor(
      limit, o.jobs,
      [&](size_t i) {
        biomech::Scenario s;
        biomech::RunResult r;
        ConditionRecord c = runCondition(spec, todo[i], &s, &r, o.prepare, o.run);
        c.keys = files.keys, c.values = files.conditions[c.id];
        yaml_ready.get();  // throws, as the writer did, if sweep.yaml could not be written
        if (o.keep_runs && c.status != "invalid")
          writeRunDirectory((dir / "runs" / std::to_string(c.id)).string(), s, r, "", false, false);
        writeFileAtomically(conditionPath(o.out_dir, c.id), conditionJson(c, files.hash).dump(2) + "\n");
        if (o.progress) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          o.progress(++finished, limit, !failedStatus(c.status) && c.status != "invalid");
        }
      },
      [&] {
        try {
          write_yaml();
        } catch (...) {
          yaml_written.set_exception(std::current_exception());
          throw;
        }
        yaml_written.set_value();
      });
  sum.ran = limit;

  // The table from the files alone: the same however the work was scheduled or interrupted.
  std::map<size_t, ConditionRecord> rows;
  for (auto& [id, c] : readConditions(o.out_dir, files.hash))
    if (id < spec.conditions.size() && o.shard.contains(id)) rows.emplace(id, std::move(c));
  writeFileAtomically((dir / "results.csv").string(), resultsCsv(files.keys, rows));
  for (const auto& [id, c] : rows)
    (c.status == "ok" ? sum.ok : failedStatus(c.status) ? sum.failed : c.status == "invalid" ? sum.invalid : sum.warned)++;
  if (o.plots) {
    // Against the swept keys alone: the controller column has one value.
    std::map<size_t, ConditionRecord> swept = with_controller ? rows : std::map<size_t, ConditionRecord>{};
    for (auto& [id, c] : swept) c.values.pop_back();
    const std::string warning =
        writeSweepPlots((dir / "plots").string(), spec.keys, with_controller ? swept : rows, spec.mode);
    if (!warning.empty()) sum.warnings.push_back(warning);
  }
  sum.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace mrknee::sweeps
