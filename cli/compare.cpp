#include "cli/compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "api/files.h"
#include "api/mrknee.h"
#include "api/plots.h"
#include "base/errors.h"
#include "cli/bound_command.h"

namespace mrknee::cli {

using namespace api;

namespace {
// The columns of the comparison: metrics of the one table (io/metric_fields.h).
const char* const kColumns[] = {"max_pos_error_deg", "max_neg_error_deg", "rms_error_deg", "swing_max_pos_error_deg",
                                "swing_max_neg_error_deg", "swing_rms_error_deg", "error_at_14pct_deg",
                                "error_at_62pct_deg", "error_at_77pct_deg", "saturated_fraction",
                                "electrical_energy_per_cycle_J", "current_cmd_tv_per_cycle_A",
                                "desired_torque_tv_per_cycle_Nm"};
bool walking(const std::vector<CompareRow>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const CompareRow& r) { return r.result.gait.has_value(); });
}

// A law that asks for no torque (fsm, constant; the bound's current schedule)
// records no desired torque (NaN, empty in timeseries.csv): its torque TV is
// not 0 but absent ("-" in the table and the README, empty in compare.csv).
bool wantsTorque(const biomech::RunResult& r) {
  return std::any_of(r.rows.begin(), r.rows.end(), [](const biomech::SampleRow& x) { return !std::isnan(x.desired_torque_nm); });
}

std::string walkTable(const std::vector<CompareRow>& rows) {
  std::string s = fmt::format("{:<9} {:>15} | {:>5} {:>5} {:>6} | {:>6} | {:>6} {:>6} | {:>6} | {}\n", "",
                              "swing RMS", "1st", "max", "impact", "stance", "toe", "slip", "stride",
                              "trips / buckling / falls");
  s += fmt::format("{:<9} {:>15} | {:>18} | {:>6} | {:>6} {:>6} | {:>6} |\n", "", "deg, +/- SD", "vertical GRF (BW)",
                   "flex.", "clear.", "mm", "SD %");
  for (const auto& r : rows) {
    if (!r.result.complete || !r.result.gait || r.result.gait->strides.empty()) {
      s += fmt::format("{:<9} failed: {}\n", r.controller, r.result.failure);
      continue;
    }
    const biomech::WalkSummary& g = *r.result.gait;
    auto f = [&g](const char* name) { return walkFigure(g, name); };
    s += fmt::format("{:<9} {:>6.2f} +/- {:<4.2f} | {:>5.2f} {:>5.2f} {:>6.2f} | {:>6.1f} | {:>6.1f} {:>6.2f} | {:>6.2f} | "
                     "{} / {} / {}\n",
                     r.controller, g.mean.swing_rms_error_deg, g.sd.swing_rms_error_deg, f("grf_vertical_peak_bw"),
                     f("grf_vertical_max_bw"), f("heel_strike_impact_bw"), f("stance_peak_flexion_deg"),
                     f("min_toe_clearance_mm"), f("foot_slip_mm"), f("stride_time_sd_pct"), f("trips"),
                     f("buckling_events"), f("falls"));
  }
  // The healthy references of the summary (cli/summary.cpp): Camargo 2021's normal walk, Winter 1992.
  s += fmt::format("{:<9} first GRF peak 1.04 BW at 11 %, stance 59 %, stance flexion 15-20 deg (Camargo normal); "
                   "toe clearance 12.9 +/- 4.5 mm (Winter 1992)\n",
                   "healthy");
  return s;
}
}  // namespace

std::string compareRowName(const std::string& entry) {
  if (entry.rfind(kPluginPrefix, 0) != 0) return entry;
  std::string stem = std::filesystem::path(entry.substr(kPluginPrefix.size())).stem().string();
  if (stem.rfind("lib", 0) == 0 && stem.size() > 3) stem = stem.substr(3);
  return "plugin-" + stem;
}

void applyCompareEntry(biomech::Scenario& s, const std::string& entry) {
  if (entry.rfind(kPluginPrefix, 0) != 0) return applySet(s, "controller.type=" + entry);
  s.controller.type = "plugin";
  s.controller.plugin_path = entry.substr(kPluginPrefix.size());
}

std::string compareTitle(const biomech::Scenario& s) {
  const std::string what = s.mode == biomech::Mode::Walk ? "strides" : "cycles";
  return fmt::format("{} ({} mode): the last {} of {} {} evaluated, {}\n", s.name, api::modeName(s.mode),
                     s.sim.eval_cycles, s.sim.cycles, what,
                     s.mode == biomech::Mode::Walk ? "mean over the strides (+/- SD)" : "errors in deg");
}

std::string compareCsv(const std::vector<CompareRow>& rows) {
  // Whole-cycle walking adds its headline figures (falls, trips and buckling, the
  // ground reaction's peaks, the stance flexion, the toe clearance, the slip and
  // how much the strides vary), chosen and ordered by their table (io/metric_fields.h).
  const bool walk = walking(rows);
  const std::vector<std::string> walk_columns = compareWalkColumns();
  std::string s = "controller,status,mode";
  for (const char* c : kColumns) s += std::string(",") + c;
  if (walk)
    for (const std::string& c : walk_columns) s += "," + c;
  s += ",bound_cost_deg2_s,efficiency\n";
  auto number = [](double v) { return std::isfinite(v) ? fmt::format(",{:.6g}", v) : std::string(","); };
  for (const auto& r : rows) {
    s += r.controller + (r.result.complete ? ",ok," : ",failed,") + (walk ? "walk" : r.result.walk ? "swing" : "bench");
    for (const char* c : kColumns) {
      const bool absent = std::string_view(c) == "desired_torque_tv_per_cycle_Nm" && !wantsTorque(r.result);
      s += r.result.complete && !absent ? fmt::format(",{:.6g}", metricValue(r.result.metrics, c)) : ",";
    }
    // A walk that fell has the figures of the strides it completed (metrics.json alike).
    if (walk)
      for (const std::string& c : walk_columns) s += r.result.gait ? number(walkFigure(*r.result.gait, c)) : ",";
    s += number(r.cost_deg2_s) + number(r.efficiency) + "\n";
  }
  return s;
}

std::string compareTable(const std::vector<CompareRow>& rows) {
  if (walking(rows)) return walkTable(rows);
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
    const std::string tv_torque =
        wantsTorque(r.result) ? fmt::format("{:.1f}", m.desired_torque_tv_per_cycle_nm) : std::string("-");
    s += fmt::format("{:<9} {:>+7.2f} {:>+7.2f} {:>6.2f} | {:>+7.2f} {:>+7.2f} {:>6.2f} | {:>+6.2f} {:>+6.2f} {:>+6.2f} | "
                     "{:>5.2f} {:>6.2f} {:>7.1f} {:>7}\n",
                     r.controller, m.max_pos_error_deg, m.max_neg_error_deg, m.rms_error_deg, m.swing_max_pos_error_deg,
                     m.swing_max_neg_error_deg, m.swing_rms_error_deg, m.error_at_14pct_deg, m.error_at_62pct_deg,
                     m.error_at_77pct_deg, m.saturated_fraction, m.electrical_energy_per_cycle_j,
                     m.current_cmd_tv_per_cycle_a, tv_torque);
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
    if (!o.out_dir.empty() && !o.force && std::filesystem::exists(o.out_dir))
      throw InputError("--out " + o.out_dir + ": exists; nothing was overwritten (use --force to replace it)");
    std::vector<std::string> warned;
    for (const auto& c : o.controllers) {
      biomech::Scenario s = base;
      applyCompareEntry(s, c);
      // Checked as simulate checks it (the stroke against the gait among it).
      const api::PreparedScenario p = api::prepareScenario(s, o.scenario_file);
      for (const auto& w : p.warnings)
        if (std::find(warned.begin(), warned.end(), w) == warned.end()) warned.push_back(w);
      prepared.push_back(p);
      scenarios.push_back(p.scenario);
    }
    for (const auto& w : warned) std::cerr << "mrknee: warning: " << w << "\n";
    // Named as the resolved scenario is (a walk after its mode, biomech/scenario.cpp).
    const std::string name = prepared.empty() ? base.name : prepared.front().scenario.name;
    dir = o.out_dir.empty() ? freshRunDirectory("runs/compare-" + name) : o.out_dir;
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << locateKeyError(o.scenario_file, e.what()) << "\n";
    return 2;
  }
  std::vector<CompareRow> rows;
  // A failed simulation is a row (result.complete false); an exception is not
  // a result of the law, so it ends the command once every worker has stopped.
  try {
    const std::vector<api::Simulation> sims = api::simulateAll(prepared, std::max(1, o.jobs));
    for (size_t i = 0; i < sims.size(); ++i) rows.push_back({compareRowName(o.controllers[i]), sims[i].result});
  } catch (const std::exception& e) {
    std::cerr << "mrknee: compare: " << e.what() << "\n";
    return 3;
  }

  // The bound: its row first, and every controller's cost and efficiency against it.
  std::vector<std::string> names;
  for (const CompareRow& r : rows) names.push_back(r.controller);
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
  if (!o.quiet) std::cout << compareTitle(scenarios.empty() ? biomech::Scenario{} : scenarios.back()) << compareTable(rows)
                          << "  files in " << dir << "\n";
  for (const auto& r : rows)
    if (!r.result.complete) return 3;
  return 0;
}

}  // namespace mrknee::cli
