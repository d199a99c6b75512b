#include "cli/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "api/mrknee.h"
#include "base/errors.h"
#include "cli/bound_command.h"
#include "io/metric_fields.h"
#include "io/outputs.h"
#include "io/run_plots.h"
#include "io/scenario_yaml.h"

namespace mrknee::cli {

using namespace io;

namespace {
// The columns of the comparison: metrics of the one table (io/metric_fields.h).
const char* const kColumns[] = {"max_pos_error_deg", "max_neg_error_deg", "rms_error_deg", "swing_max_pos_error_deg",
                                "swing_max_neg_error_deg", "swing_rms_error_deg", "error_at_14pct_deg",
                                "error_at_62pct_deg", "error_at_77pct_deg", "saturated_fraction",
                                "electrical_energy_per_cycle_J", "current_cmd_tv_per_cycle_A",
                                "desired_torque_tv_per_cycle_Nm"};
}  // namespace

std::string compareCsv(const std::vector<CompareRow>& rows) {
  std::string s = "controller,status";
  for (const char* c : kColumns) s += std::string(",") + c;
  s += ",bound_cost_deg2_s,efficiency\n";
  auto number = [](double v) { return std::isfinite(v) ? fmt::format(",{:.6g}", v) : std::string(","); };
  for (const auto& r : rows) {
    s += r.controller + (r.result.complete ? ",ok" : ",failed");
    for (const char* c : kColumns)
      s += r.result.complete ? fmt::format(",{:.6g}", r.result.metrics.*metricField(c).member) : ",";
    s += number(r.cost_deg2_s) + number(r.efficiency) + "\n";
  }
  return s;
}

std::string compareTable(const std::vector<CompareRow>& rows) {
  std::string s = fmt::format("{:<9} {:>7} {:>7} {:>6} | {:>7} {:>7} {:>6} | {:>6} {:>6} {:>6} | {:>5} {:>6} {:>7} {:>7}\n",
                              "", "max+", "max-", "rms", "sw.max+", "sw.max-", "sw.rms", "@14%", "@62%", "@77%", "sat",
                              "E/cyc", "TV(I)", "TV(tau)");
  const bool bound = !rows.empty() && std::isfinite(rows.front().efficiency);
  if (bound) s.insert(s.size() - 1, fmt::format(" | {:>8} {:>5}", "cost", "eff."));
  s += fmt::format("{:<9} {:>22} | {:>22} | {:>20} | {:>5} {:>6} {:>7} {:>7}", "", "whole cycle (deg)", "swing (deg)",
                   "checkpoints (deg)", "frac", "J", "A/cyc", "Nm/cyc");
  s += bound ? fmt::format(" | {:>8} {:>5}\n", "deg^2 s", "") : "\n";
  for (const auto& r : rows) {
    if (!r.result.complete) {
      s += fmt::format("{:<9} failed: {}\n", r.controller, r.result.failure);
      continue;
    }
    const auto& m = r.result.metrics;
    s += fmt::format("{:<9} {:>+7.2f} {:>+7.2f} {:>6.2f} | {:>+7.2f} {:>+7.2f} {:>6.2f} | {:>+6.2f} {:>+6.2f} {:>+6.2f} | "
                     "{:>5.2f} {:>6.2f} {:>7.1f} {:>7.1f}\n",
                     r.controller, m.max_pos_error_deg, m.max_neg_error_deg, m.rms_error_deg, m.swing_max_pos_error_deg,
                     m.swing_max_neg_error_deg, m.swing_rms_error_deg, m.error_at_14pct_deg, m.error_at_62pct_deg,
                     m.error_at_77pct_deg, m.saturated_fraction, m.electrical_energy_per_cycle_j,
                     m.current_cmd_tv_per_cycle_a, m.desired_torque_tv_per_cycle_nm);
    if (bound) s.insert(s.size() - 1, fmt::format(" | {:>8.3f} {:>5.3f}", r.cost_deg2_s, r.efficiency));
  }
  if (bound)
    s += "efficiency: the bound's cost over the controller's (1 = the best any schedule reaches; bound.json has "
         "the optimiser's report)\n";
  s += fmt::format("{:<9} {:>+7.2f} {:>+7.2f} {:>6} | (Zuo et al. 2021, Fig. 21: +9.4 at 62 %, -4.7 at 14 %, -3.8 at 77 %)\n",
                   "seed", 9.4, -4.7, "-");
  return s;
}

int compareCommand(const CompareOptions& o) {
  std::vector<api::PreparedScenario> prepared;
  std::vector<biomech::Scenario> scenarios;
  std::string dir;
  try {
    biomech::Scenario base = o.scenario_file.empty() ? biomech::Scenario{} : loadScenario(o.scenario_file);
    for (const auto& set : o.sets) applySet(base, set);
    dir = o.out_dir.empty() ? freshRunDirectory("runs/compare-" + base.name) : o.out_dir;
    if (!o.out_dir.empty() && !o.force && std::filesystem::exists(dir))
      throw InputError("--out " + dir + ": exists; nothing was overwritten (use --force to replace it)");
    std::vector<std::string> warned;
    for (const auto& c : o.controllers) {
      biomech::Scenario s = base;
      applySet(s, "controller.type=" + c);
      // Checked as simulate checks it (the stroke against the gait among it).
      const api::PreparedScenario p = api::prepareScenario(s, o.scenario_file);
      for (const auto& w : p.warnings)
        if (std::find(warned.begin(), warned.end(), w) == warned.end()) warned.push_back(w);
      prepared.push_back(p);
      scenarios.push_back(p.scenario);
    }
    for (const auto& w : warned) std::cerr << "mrknee: warning: " << w << "\n";
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << locateKeyError(o.scenario_file, e.what()) << "\n";
    return 2;
  }
  std::vector<CompareRow> rows;
  // A failed simulation is a row (result.complete false); an exception is not
  // a result of the law, so it ends the command once every worker has stopped.
  try {
    const std::vector<api::Simulation> sims = api::simulateAll(prepared, std::max(1, o.jobs));
    for (size_t i = 0; i < sims.size(); ++i) rows.push_back({o.controllers[i], sims[i].result});
  } catch (const std::exception& e) {
    std::cerr << "mrknee: compare: " << e.what() << "\n";
    return 3;
  }

  // The bound: its row first, and every controller's cost and efficiency against it.
  std::vector<std::string> names = o.controllers;
  std::string bound_json;
  if (o.bound) {
    try {
      biomech::Scenario b = scenarios.empty() ? biomech::Scenario{} : scenarios.front();
      const bound::BoundResult res = api::computeBound(b, [&](const std::string& line) {
        if (!o.quiet) std::cerr << "mrknee bound: " << line << "\n";
      });
      for (CompareRow& r : rows) {
        r.cost_deg2_s = r.result.complete ? api::boundCostOfRun(res, r.result) : NAN;
        r.efficiency = efficiency(res.replay_cost, r.cost_deg2_s);
      }
      rows.insert(rows.begin(), CompareRow{"bound", res.replay, res.replay_cost, 1.0});
      scenarios.insert(scenarios.begin(), res.scenario);
      names.insert(names.begin(), "bound");
      bound_json = boundJson(res);
    } catch (const InputError& e) {
      std::cerr << "mrknee: --bound: " << e.what() << "\n";
      return 2;
    }
  }
  std::filesystem::create_directories(dir);
  if (!bound_json.empty()) writeFileAtomically((std::filesystem::path(dir) / "bound.json").string(), bound_json);
  for (size_t i = 0; i < rows.size(); ++i)
    writeRunDirectory((std::filesystem::path(dir) / rows[i].controller).string(), scenarios[i], rows[i].result, "",
                      o.force);
  writeFileAtomically((std::filesystem::path(dir) / "compare.csv").string(), compareCsv(rows));
  if (runPlotsEnabled()) {
    std::vector<const biomech::RunResult*> results;
    for (const auto& r : rows) results.push_back(&r.result);
    if (const std::string w = writeComparePlots((std::filesystem::path(dir) / "plots").string(), names,
                                                scenarios, results);
        !w.empty())
      std::cerr << "mrknee: warning: " << dir << "/plots: " << w << "\n";
  }
  if (!o.quiet) std::cout << compareTable(rows) << "  files in " << dir << "\n";
  for (const auto& r : rows)
    if (!r.result.complete) return 3;
  return 0;
}

}  // namespace mrknee::cli
