#include "cli/commands.h"

#include "api/mrknee.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <ctime>
#include <filesystem>
#include <iostream>

#include "api/files.h"
#include "api/keys.h"
#include "base/errors.h"
#include "base/version.h"
#include "cli/bound_command.h"
#include "cli/compare.h"
#include "cli/damper_command.h"
#include "cli/gait_command.h"
#include "cli/geometry_command.h"
#include "cli/render_command.h"
#include "cli/summary.h"
#include "cli/sweep_command.h"

namespace mrknee::cli {

int simulateCommand(const SimulateOptions& o) {
  biomech::Scenario s;
  biomech::RunResult r;
  std::string dir;
  try {
    s = o.scenario_file.empty() ? biomech::Scenario{} : api::loadScenario(o.scenario_file);
    for (const auto& set : o.sets) api::applySet(s, set);
    const api::PreparedScenario prepared = api::prepareScenario(s, o.scenario_file);
    for (const auto& w : prepared.warnings) std::cerr << "mrknee: warning: " << w << "\n";
    s = prepared.scenario;
    dir = o.out_dir.empty() ? api::freshRunDirectory("runs/" + s.name) : o.out_dir;
    // Refused before the run, so nobody waits for a result that cannot be written.
    if (!o.out_dir.empty() && !o.force && std::filesystem::exists(dir))
      throw InputError("--out " + dir + ": exists; nothing was overwritten (use --force to replace it)");
    const api::Simulation sim = api::simulate(prepared);
    r = sim.result;
    api::saveRun(sim, dir, o.force);
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << api::locateKeyError(o.scenario_file, e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {  // from the libraries' own checks (gait names, ...)
    std::cerr << "mrknee: " << (o.scenario_file.empty() ? "scenario" : o.scenario_file) << ": " << e.what() << "\n";
    return 2;
  }
  if (!r.complete) {
    if (!o.quiet) std::cout << walkFailureSummary(s, r);
    std::cerr << "mrknee: simulation failed " << r.failure << "\n"
              << "mrknee: the time series up to the failure is in " << dir << " (metrics.json: complete false)\n";
    return 3;
  }
  if (!o.quiet) std::cout << summaryTable(s, r) << "  files in " << dir << "\n";
  return 0;
}

int scenarioShowCommand() {
  std::cout << "# mrknee default scenario: the seed's bench test (Zuo et al. 2021). Edit and run with\n"
               "#   mrknee simulate FILE.yaml\n"
            << api::scenarioYaml(biomech::Scenario{});
  return 0;
}

int scenarioKeysCommand() {
  for (const auto& k : api::scenarioKeys()) std::cout << fmt::format("{:<34} {}\n", k.key, k.doc);
  return 0;
}

namespace {
// compare's --controllers, checked before anything runs and in the option's own
// words (not as the controller.type key it sets): "" or what is wrong.
std::string controllersProblem(const std::vector<std::string>& names) {
  std::string choices;
  for (const std::string& n : api::controllerNames()) choices += (choices.empty() ? "" : ", ") + n;
  for (size_t i = 0; i < names.size(); ++i) {
    const bool plugin = names[i].rfind(kPluginPrefix, 0) == 0;
    if (plugin && names[i].size() == kPluginPrefix.size()) return names[i] + ": expected plugin:PATH, a shared library";
    if (!plugin && !api::isController(names[i])) {
      const std::string hint = api::closestChoice(names[i], api::controllerNames());
      return "no controller " + names[i] + (hint.empty() ? "" : " (did you mean " + hint + "?)") + "; expected " + choices +
             " or plugin:PATH";
    }
    for (size_t j = 0; j < i; ++j) {
      if (names[j] == names[i]) return names[i] + " given twice; each controller is one row of the table";
      if (compareRowName(names[j]) == compareRowName(names[i]))
        return names[j] + " and " + names[i] + " would both be the row " + compareRowName(names[i]) + "; rename one";
    }
  }
  return "";
}
}  // namespace

int run(int argc, char** argv);

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // I/O and the unforeseen: a message, not a crash
    std::cerr << "mrknee: error: " << e.what() << "\n";
    return 1;
  }
}

int run(int argc, char** argv) {
  CLI::App app{"mrknee: a simulator of magnetorheological prosthetic knees"};
  app.set_version_flag("--version", std::string(kVersion) + " (" + api::simbodyBuild() + ")");
  app.require_subcommand(1);

  SimulateOptions sim;
  auto* simulate = app.add_subcommand("simulate", "run a scenario (default: the seed's bench test) and print its metrics");
  simulate->add_option("scenario", sim.scenario_file, "scenario YAML file")->check(CLI::ExistingFile);
  simulate->add_option("--set", sim.sets, "override a key: --set controller.rate_hz=200 (repeatable)");
  simulate->add_option("--out", sim.out_dir, "run directory (default runs/<scenario name>, numbered if it exists)");
  simulate->add_flag("--force", sim.force, "replace an existing --out directory");
  simulate->add_flag("--quiet", sim.quiet, "print nothing on success");

  CompareOptions cmp;
  auto* compare = app.add_subcommand("compare", "run one scenario under several controllers and tabulate them");
  compare->add_option("scenario", cmp.scenario_file, "scenario YAML file")->check(CLI::ExistingFile);
  std::string law_names;
  for (const std::string& n : api::controllerNames()) law_names += (law_names.empty() ? "" : ",") + n;
  compare->add_option("--controllers", cmp.controllers, "comma-separated: " + law_names + ", plugin:PATH (a C plugin)")
      ->delimiter(',');
  compare->add_option("--set", cmp.sets, "override a key for every controller (repeatable)");
  compare->add_option("--out", cmp.out_dir, "directory (default runs/compare-<scenario name>)");
  compare->add_option("--jobs", cmp.jobs, "parallel runs (default 1)")->check(CLI::PositiveNumber);
  compare->add_flag("--quiet", cmp.quiet, "print nothing on success");
  compare->add_flag("--force", cmp.force, "replace an existing --out directory");
  compare->add_flag("--bound", cmp.bound, "add the passivity bound's row and an efficiency column (mrknee bound)");

  SweepOptions swp;
  std::function<int()> geometry_action;
  addGeometryCommand(app, geometry_action);
  std::function<int()> damper_action;
  addDamperCommand(app, damper_action);
  std::function<int()> render_action;
  addRenderCommand(app, render_action);
  std::function<int()> bound_action;
  addBoundCommand(app, bound_action);

  auto* sweep = app.add_subcommand("sweep", "run a grid, list or Monte Carlo of scenario variations (README: Sweeps)");
  sweep->add_option("sweep", swp.sweep_file, "sweep YAML file")->required()->check(CLI::ExistingFile);
  sweep->add_option("--jobs", swp.jobs, "parallel runs (default: the number of hardware threads)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--shard", swp.shard, "run only shard K of N (id % N == K-1); default from SLURM_ARRAY_TASK_*");
  sweep->add_option("--out", swp.out_dir, "directory (default runs/sweep-<file name>)");
  sweep->add_flag("--resume", swp.resume, "skip the conditions already in DIR/conditions/");
  sweep->add_flag("--force", swp.force, "rerun every condition of a sweep already in DIR");
  sweep->add_flag("--keep-runs", swp.keep_runs, "also write DIR/runs/<id>/ as simulate does");
  sweep->add_flag("--no-plots", swp.no_plots, "do not write DIR/plots/");
  sweep->add_flag("--quiet", swp.quiet, "no progress and no summary");
  sweep->add_flag("--allow-large", swp.allow_large,
                  "run a sweep of more than " + std::to_string(sweeps::kLargeSweepConditions) + " conditions");

  MergeOptions mrg;
  auto* merge = app.add_subcommand("merge", "combine the shard directories of one sweep into one results.csv");
  merge->add_option("dirs", mrg.dirs, "shard directories (--out of each mrknee sweep)")->required();
  merge->add_option("--out", mrg.out_file, "file (default results.csv in the first directory's parent)");
  merge->add_flag("--quiet", mrg.quiet, "print nothing on success");

  auto* gait = app.add_subcommand("gait", "the reference gaits");
  gait->require_subcommand(1);
  auto* gait_list = gait->add_subcommand("list", "the built-in gaits and the other sources");
  GaitShowOptions gshow;
  auto* gait_show = gait->add_subcommand("show", "print (or write) a gait's curves over the cycle");
  gait_show->add_option("name", gshow.name, "a built-in name, zuo2021-table2, library, or a gait file")->required();
  gait_show->add_option("--speed", gshow.speed_mps, "library: walking speed (m/s)");
  gait_show->add_option("--incline", gshow.incline_deg, "library: incline (deg)");
  gait_show->add_flag("--extrapolate", gshow.extrapolate, "library: clamp outside the data with a warning");
  gait_show->add_option("--out", gshow.out_file, "write the CSV to this file");
  gait_show->add_option("--cycle", gshow.cycle_s, "a gait-percent file: its stride time (s)")->check(CLI::PositiveNumber);
  auto* gait_sines = gait->add_subcommand("sines", "refit the seed's six-sine form (eq. 1-2) to a gait, as Table 2");
  gait_sines->add_option("name", gshow.name, "a built-in name, library, or a gait file")->required();
  gait_sines->add_option("--speed", gshow.speed_mps, "library: walking speed (m/s)");
  gait_sines->add_option("--incline", gshow.incline_deg, "library: incline (deg)");
  gait_sines->add_option("--out", gshow.out_file, "write the table to this file");
  gait_sines->add_option("--cycle", gshow.cycle_s, "a gait-percent file: its stride time (s)")->check(CLI::PositiveNumber);

  auto* scenario = app.add_subcommand("scenario", "the scenario format");
  scenario->require_subcommand(1);
  auto* show = scenario->add_subcommand("show", "print the built-in default scenario as YAML");
  auto* keys = scenario->add_subcommand("keys", "list every scenario key with its unit");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (simulate->parsed()) return simulateCommand(sim);
  if (compare->parsed()) {
    if (const std::string bad = controllersProblem(cmp.controllers); !bad.empty()) {
      std::cerr << "mrknee: --controllers: " << bad << "\n";
      return 2;
    }
    return compareCommand(cmp);
  }
  if (sweep->parsed()) return sweepCommand(swp);
  if (geometry_action) return geometry_action();
  if (damper_action) return damper_action();
  if (render_action) return render_action();
  if (bound_action) return bound_action();
  if (merge->parsed()) return mergeCommand(mrg);
  if (gait_list->parsed()) return gaitListCommand();
  if (gait_show->parsed()) return gaitShowCommand(gshow);
  if (gait_sines->parsed()) return gaitSinesCommand(gshow);
  if (show->parsed()) return scenarioShowCommand();
  if (keys->parsed()) return scenarioKeysCommand();
  return 2;
}

}  // namespace mrknee::cli
