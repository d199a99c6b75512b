#include "cli/bound_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <variant>

#include "api/files.h"
#include "api/keys.h"
#include "api/mrknee.h"
#include "api/plots.h"
#include "base/errors.h"

namespace mrknee::cli {

using namespace api;
using io::PlotError;
using io::PlotSeries;
using io::PlotSpec;
using io::PlotStyle;

namespace {

struct BoundOptions {
  std::string scenario_file;
  std::vector<std::string> sets;
  std::string out_dir;
  bool force = false, quiet = false;
};

const char* kStatement =
    "A local optimum of the command schedule, with a perfect model and perfect preview, on the bench: no "
    "controller on this damper and geometry can beat it under this cost unless a better local optimum exists "
    "(the best of the starts listed; the spread of their results shows how local it is).";

// The start the bound took, by name (the last start when none matches).
const bound::StartReport& bestStart(const bound::BoundResult& b) {
  for (const auto& st : b.starts)
    if (st.name == b.best_start) return st;
  return b.starts.back();
}

// What to do when the start the bound took did not converge: at the iteration
// limit, more iterations (four times as many: the default bench's cost still
// moves by 0.2 % from 200 to 400, biomech/scenario.h BoundParams); otherwise
// more starts.
std::string furtherHint(const bound::BoundResult& b) {
  const bound::StartReport& st = bestStart(b);
  if (st.solve.status.rfind("iteration limit", 0) == 0)
    return fmt::format("raise bound.max_iterations (now {}; e.g. --set bound.max_iterations={})",
                       b.scenario.bound.max_iterations, 4 * b.scenario.bound.max_iterations);
  return fmt::format("try more starts (bound.starts, now {}) or another bound.seed", b.scenario.bound.starts);
}

// "iteration limit" of "iteration limit (ended above its start: the start kept)".
std::string statusWords(const bound::StartReport& st) { return st.solve.status.substr(0, st.solve.status.find(" (")); }

std::string statement(const bound::BoundResult& b) {
  if (b.converged) return kStatement;
  const bound::StartReport& st = bestStart(b);
  return fmt::format("Not converged ({}): the start it took, {}, stopped after {} iterations before IPOPT's "
                     "convergence test held, so this schedule is the best found so far, not a local optimum; "
                     "further iterations can only lower the bound's cost, and so each controller's efficiency against it. To get "
                     "further, {}.",
                     statusWords(st), st.name, st.solve.iterations, furtherHint(b));
}

// Every bound.* key as the run used it (the key table's words and units).
nlohmann::json boundSettings(const biomech::Scenario& s) {
  nlohmann::json j = nlohmann::json::object();
  for (const biomech::KeyDef& def : api::scenarioKeys()) {
    if (def.key.rfind("bound.", 0) != 0) continue;
    std::visit([&](const auto& v) { j[def.key.substr(6)] = v; }, def.get(s));
  }
  return j;
}

// The bound's tracking figures, from the one table of metrics (io/metric_fields.h).
nlohmann::json metricsOf(const biomech::Metrics& m) {
  nlohmann::json j;
  for (const char* name : {"rms_error_deg", "max_pos_error_deg", "max_neg_error_deg", "swing_rms_error_deg",
                           "swing_max_pos_error_deg", "swing_max_neg_error_deg", "saturated_fraction"})
    j[name] = metricValue(m, name);
  return j;
}

// plots/controllers/: the bound's knee angle and error beside every shipped
// controller's on the same scenario (compare's figures), and the command held
// (command.png: the bound's current beside the scenario's controller's and the
// cheapest controller's). Drawn once the run
// directory is in place, each picture whole (io/plot.h); a warning at worst.
void writeControllerPlots(const std::string& dir, const bound::BoundResult& b) {
  std::vector<std::string> names{"bound"};
  std::vector<biomech::Scenario> scenarios{b.scenario};
  std::vector<const biomech::RunResult*> results{&b.replay};
  for (const auto& c : b.controllers) {
    if (!c.run.complete) continue;
    names.push_back(c.type);
    scenarios.push_back(b.scenario);
    scenarios.back().controller.type = c.type;
    results.push_back(&c.run);
  }
  const std::string plots = (std::filesystem::path(dir) / "plots" / "controllers").string();
  if (const std::string w = writeComparePlots(plots, names, scenarios, results); !w.empty()) {
    std::cerr << "mrknee: warning: " << plots << ": " << w << "\n";
    return;
  }
  // The command held over the last evaluated cycle, against gait percent: the bound's, the scenario's own
  // controller's and the cheapest controller's (all six on one figure are a solid band of switching).
  const biomech::Scenario& s = b.scenario;
  const bound::ControllerRun* cheapest = nullptr;
  for (const auto& c : b.controllers)
    if (std::isfinite(c.cost) && (!cheapest || c.cost < cheapest->cost)) cheapest = &c;
  const bool torque = s.controller.actuator == biomech::Actuator::IdealTorque;
  const double end = s.sim.cycles * s.gait.cycle_s, from = end - s.gait.cycle_s, slack = 0.5 / s.controller.rate_hz;
  PlotSpec spec(fmt::format("The command of the bound's schedule and of the controllers over the last evaluated cycle\n"
                            "{} (bench mode), t = {:g} to {:g} s",
                            s.name, from, end),
                "gait cycle (%, 0 = heel strike of the reference)",
                torque ? "commanded knee torque (N m)" : "commanded coil current (A)");
  spec.style = PlotStyle::Lines;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0 && names[i] != s.controller.type && !(cheapest && names[i] == cheapest->type)) continue;
    PlotSeries line;
    line.label = i == 0 ? "bound" : names[i] + (cheapest && names[i] == cheapest->type ? " (the cheapest controller)" : "");
    for (const biomech::SampleRow& row : results[i]->rows)
      if (row.time_s >= from - slack && row.time_s < end - slack) {
        line.x.push_back(row.gait_percent);
        line.y.push_back(torque ? row.desired_torque_nm : row.current_cmd_a);
      }
    spec.series.push_back(std::move(line));
  }
  try {
    api::plotLines(spec, (std::filesystem::path(plots) / "command").string());
  } catch (const PlotError& e) {
    std::cerr << "mrknee: warning: " << plots << ": " << e.what() << "\n";
  }
}

int boundCommand(const BoundOptions& o) {
  bound::BoundResult b;
  std::string dir;
  try {
    biomech::Scenario s = o.scenario_file.empty() ? biomech::Scenario{} : loadScenario(o.scenario_file);
    for (const auto& set : o.sets) applySet(s, set);
    const api::PreparedScenario prepared = api::prepareScenario(s, o.scenario_file);
    for (const auto& w : prepared.warnings) std::cerr << "mrknee: warning: " << w << "\n";
    dir = o.out_dir.empty() ? freshRunDirectory("runs/bound-" + prepared.scenario.name) : o.out_dir;
    if (!o.out_dir.empty() && !o.force && std::filesystem::exists(dir))
      throw InputError("--out " + dir + ": exists; nothing was overwritten (use --force to replace it)");
    const std::string start = utcNow();
    b = api::computeBound(prepared.scenario, [&](const std::string& line) {
      if (!o.quiet) std::cerr << "mrknee bound: " << line << "\n";
    });
    // scenario.yaml and run.json replace the run directory's own (written before the extra files).
    writeRunDirectory(dir, b.scenario, b.replay, start, o.force, true,
                      {{"bound.json", boundJson(b)},
                       {"scenario.yaml", boundScenarioYaml(b.scenario)},
                       {"run.json", boundRunJson(b, start)}});
    if (runPlotsEnabled()) writeControllerPlots(dir, b);
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << locateKeyError(o.scenario_file, e.what()) << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "mrknee: " << (o.scenario_file.empty() ? "scenario" : o.scenario_file) << ": " << e.what() << "\n";
    return 2;
  }
  if (!b.replay.complete) {
    std::cerr << "mrknee: the bound's schedule failed in the Simbody replay " << b.replay.failure << "\n";
    return 3;
  }
  if (!o.quiet) std::cout << boundTable(b) << "  files in " << dir << "\n";
  return 0;
}

}  // namespace

double efficiency(double bound_cost, double controller_cost) {
  if (!std::isfinite(controller_cost) || controller_cost <= 0) return 0;
  return bound_cost / controller_cost;
}

std::string boundJson(const bound::BoundResult& b) {
  nlohmann::json starts = nlohmann::json::array();
  for (const auto& st : b.starts)
    starts.push_back({{"start", st.name},
                      {"start_cost_deg2_s", st.start_cost},
                      {"cost_deg2_s", st.solve.cost},
                      {"nlp_cost_deg2_s", st.solve.nlp_cost},
                      {"iterations", st.solve.iterations},
                      {"constraint_violation", st.solve.constraint_violation},
                      {"periodicity_gap", st.solve.periodicity_gap},
                      {"feasible", st.solve.feasible},
                      {"status", st.solve.status}});
  nlohmann::json controllers = nlohmann::json::array();
  for (const auto& c : b.controllers) {
    nlohmann::json j{{"controller", c.type}, {"complete", c.run.complete}};
    j["cost_deg2_s"] = std::isfinite(c.cost) ? nlohmann::json(c.cost) : nlohmann::json(nullptr);
    j["efficiency"] = efficiency(b.replay_cost, c.cost);
    if (c.run.complete) j["metrics"] = metricsOf(c.run.metrics);
    controllers.push_back(j);
  }
  double spread = 0;
  for (const auto& st : b.starts) spread = std::max(spread, st.solve.cost - b.cost);
  const nlohmann::json j{
      {"statement", statement(b)},
      {"converged", b.converged},
      {"rerun", "mrknee bound DIR/scenario.yaml, DIR the run directory of this bound, writes this file again; "
                "mrknee simulate of that file runs controller.type instead"},
      {"cost", "sum over the evaluated samples of w e^2 dt (deg^2 s; w = 1 in swing, bound.stance_weight in stance) "
               "+ bound.current_change_weight * sum (c[k+1] - c[k])^2"},
      {"bound",
       {{"cost_deg2_s", b.replay_cost},
        {"optimiser_cost_deg2_s", b.cost},
        {"metrics", metricsOf(b.replay.metrics)},
        {"replay_max_deviation_deg", b.replay_max_deviation_deg},
        {"periodic", b.scenario.bound.periodic},
        {"periodicity_gap_deg", b.periodicity_gap_deg},
        {"periodicity_gap_deg_s", b.periodicity_gap_deg_s},
        {"saturated_fraction_tolerance",
         "a sample is saturated when its command is within " + fmt::format("{:g}", bound::kAtLimitFraction) +
             " of the command range of a limit"}}},
      {"weights",
       {{"swing", 1.0},
        {"stance", b.scenario.bound.stance_weight},
        {"command_change", b.scenario.bound.current_change_weight},
        {"units", "swing and stance: per deg^2 s of squared error; command_change: deg^2 s per A^2 of each change "
                  "(ideal torque: per (N m)^2)"}}},
      {"settings", boundSettings(b.scenario)},
      {"optimiser",
       {{"solver", "IPOPT (interior point), limited-memory quasi-Newton Hessian"},
        {"method", b.segments > 1 ? "multiple shooting" : "single shooting"},
        {"segments", b.segments},
        {"variables", b.variables},
        {"constraints", b.constraints},
        {"rk4_substeps_per_sample", b.scenario.bound.substeps},
        {"starts", starts},
        {"best_start", b.best_start},
        {"worst_start_above_best_deg2_s", spread},
        {"gradient_check",
         {{"components", b.gradient.components},
          {"max_abs_error", b.gradient.max_abs_error},
          {"max_rel_error", b.gradient.max_rel_error}}}}},
      {"controllers", controllers}};
  return j.dump(2) + "\n";
}

std::string boundTable(const bound::BoundResult& b) {
  const biomech::Scenario& s = b.scenario;
  std::string out = fmt::format("{} | passivity bound over the last {} of {} cycles | {} at {:g} Hz, Imax {:g} A\n",
                                s.name, s.sim.eval_cycles, s.sim.cycles,
                                s.controller.actuator == biomech::Actuator::IdealTorque ? "ideal torque" : "MR damper",
                                s.controller.rate_hz, s.damper.i_max_a);
  out += fmt::format("  {:<10} {:>12} {:>10} {:>9} {:>9} {:>15} {:>15}\n", "", "cost deg^2 s", "efficiency", "RMS deg",
                     "swing RMS", "max +/- deg", "swing max +/-");
  auto row = [&](const std::string& name, double cost, double eff, const biomech::Metrics& m) {
    out += fmt::format("  {:<10} {:>12.4f} {:>10.3f} {:>9.2f} {:>9.2f} {:>15} {:>15}\n", name, cost, eff,
                       m.rms_error_deg, m.swing_rms_error_deg,
                       fmt::format("{:+.2f}/{:+.2f}", m.max_pos_error_deg, m.max_neg_error_deg),
                       fmt::format("{:+.2f}/{:+.2f}", m.swing_max_pos_error_deg, m.swing_max_neg_error_deg));
  };
  row("bound", b.replay_cost, 1.0, b.replay.metrics);
  for (const auto& c : b.controllers) {
    if (c.run.complete)
      row(c.type, c.cost, efficiency(b.replay_cost, c.cost), c.run.metrics);
    else
      out += fmt::format("  {:<10} failed: {}\n", c.type, c.run.failure);
  }
  out += fmt::format("  optimiser: IPOPT, {} ({} segments), {} starts:", b.segments > 1 ? "multiple shooting" : "single shooting",
                     b.segments, b.starts.size());
  for (const auto& st : b.starts) out += fmt::format(" {} {:.4f};", st.name, st.solve.cost);
  const std::string checks = fmt::format("replay through Simbody within {:.4f} deg; gradient check max rel. error {:.1e}; "
                                         "{:.1f} s\n",
                                         b.replay_max_deviation_deg, b.gradient.max_rel_error, b.seconds);
  if (b.converged)
    out += "\n  a local optimum (best of the starts); " + checks;
  else
    out += fmt::format("\n  NOT CONVERGED ({}): the best schedule found so far, not a local optimum;\n  to get further, {}\n  {}",
                       statusWords(bestStart(b)), furtherHint(b), checks);
  return out;
}

std::string boundScenarioYaml(const biomech::Scenario& resolved) {
  return "# The scenario of a passivity bound (mrknee bound), every key resolved. Rerun the bound with\n"
         "#   mrknee bound scenario.yaml\n"
         "# which writes the same bound.json. `mrknee simulate scenario.yaml` runs controller.type instead.\n" +
         scenarioYaml(resolved);
}

std::string boundRunJson(const bound::BoundResult& b, const std::string& start_time_utc) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(runJson(b.replay, start_time_utc));
  // What depends on the machine and the clock stays out of bound.json (docs/ARCHITECTURE.md, "What a run writes").
  j["bound_seconds"] = b.seconds;
  nlohmann::ordered_json starts = nlohmann::ordered_json::array();
  for (const auto& st : b.starts) starts.push_back({{"start", st.name}, {"seconds", st.solve.seconds}});
  j["bound_start_seconds"] = starts;
  return j.dump(2) + "\n";
}

void addBoundCommand(CLI::App& app, std::function<int()>& action) {
  auto o = std::make_shared<BoundOptions>();
  auto* c = app.add_subcommand("bound", "the passivity bound: the best tracking any command schedule reaches on this "
                                        "damper and geometry (README: The passivity bound)");
  c->add_option("scenario", o->scenario_file, "scenario YAML file (bench mode)")->check(CLI::ExistingFile);
  c->add_option("--set", o->sets, "override a key: --set damper.i_max_a=1 (repeatable)");
  c->add_option("--out", o->out_dir, "run directory (default runs/bound-<scenario name>, numbered if it exists)");
  c->add_flag("--force", o->force, "replace an existing --out directory");
  c->add_flag("--quiet", o->quiet, "print nothing on success");
  c->callback([o, &action] { action = [o] { return boundCommand(*o); }; });
}

}  // namespace mrknee::cli
