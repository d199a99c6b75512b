// `mrknee geometry`: the variants over their gait (studies/geometry_study.h), as a table.
#include "cli/geometry_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "api/files.h"
#include "api/mrknee.h"
#include "base/errors.h"

namespace fs = std::filesystem;

namespace mrknee::cli {

using namespace api;

namespace {
std::string toggleText(const geometry::VariantReport& r) {
  return r.toggle_deg ? fmt::format("{:.1f}", *r.toggle_deg) : "";
}

std::string table(const std::vector<geometry::VariantReport>& rs) {
  std::string out = fmt::format("{:<20} {:>7} {:>7} {:>6} {:>6} {:>4} {:>6} {:>6} {:>6} {:>7} {:>7} {:>6}\n", "variant",
                                "l_min", "l_max", "needs", "has", "fits", "d@10", "d@30", "d@60", "T 0A", "T Imax",
                                "toggle");
  out += fmt::format("{:<20} {:>7} {:>7} {:>6} {:>6} {:>4} {:>6} {:>6} {:>6} {:>7} {:>7} {:>6}\n", "", "mm", "mm",
                     "mm", "mm", "", "mm", "mm", "mm", "N m", "N m", "deg");
  for (const auto& r : rs)
    out += fmt::format("{:<20} {:>7.1f} {:>7.1f} {:>6.1f} {:>6.1f} {:>4} {:>6.1f} {:>6.1f} {:>6.1f} {:>7.2f} {:>7.2f} {:>6}\n",
                       r.name, r.length_min_m * 1e3, r.length_max_m * 1e3, r.stroke_needed_m * 1e3,
                       r.stroke_available_m * 1e3, r.fits ? "yes" : "no", r.arm_10_m * 1e3, r.arm_30_m * 1e3,
                       r.arm_60_m * 1e3, r.max_braking0_nm, r.max_braking_imax_nm, toggleText(r));
  return out;
}

// The variants ranked by their bound: what each geometry makes possible, not
// what one controller's tuning reaches on it (issue 16).
struct Ranked {
  std::string name;
  bound::BoundResult b;
};

const bound::ControllerRun* bestController(const bound::BoundResult& b) {
  const bound::ControllerRun* best = nullptr;
  for (const auto& c : b.controllers)
    if (std::isfinite(c.cost) && (!best || c.cost < best->cost)) best = &c;
  return best;
}

std::string rankingCsv(const std::vector<Ranked>& rs) {
  std::string out = "rank,variant,bound_cost_deg2_s,bound_rms_error_deg,bound_swing_rms_error_deg,"
                    "bound_max_pos_error_deg,bound_max_neg_error_deg,best_controller,best_controller_cost_deg2_s\n";
  for (size_t i = 0; i < rs.size(); ++i) {
    const auto& b = rs[i].b;
    const bound::ControllerRun* best = bestController(b);
    const auto& m = b.replay.metrics;
    out += fmt::format("{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{}\n", i + 1, rs[i].name, b.replay_cost,
                       m.rms_error_deg, m.swing_rms_error_deg, m.max_pos_error_deg, m.max_neg_error_deg,
                       best ? best->type : "", best ? fmt::format("{:.6g}", best->cost) : "");
  }
  return out;
}

std::string rankingTable(const std::vector<Ranked>& rs) {
  std::string out = fmt::format("{:<4} {:<20} {:>12} {:>8} {:>9} {:>15}   best controller\n", "rank", "variant",
                                "bound deg^2s", "RMS deg", "swing RMS", "max +/- deg");
  for (size_t i = 0; i < rs.size(); ++i) {
    const auto& b = rs[i].b;
    const auto& m = b.replay.metrics;
    const bound::ControllerRun* best = bestController(b);
    out += fmt::format("{:<4} {:<20} {:>12.3f} {:>8.2f} {:>9.2f} {:>15}   {}\n", i + 1, rs[i].name, b.replay_cost,
                       m.rms_error_deg, m.swing_rms_error_deg,
                       fmt::format("{:+.2f}/{:+.2f}", m.max_pos_error_deg, m.max_neg_error_deg),
                       best ? fmt::format("{} {:.3f}", best->type, best->cost) : "-");
  }
  return out;
}

}  // namespace

int geometryCommand(const GeometryOptions& o) {
  // As simulate and compare: the default directory is numbered when it exists,
  // an --out that exists is refused before any work unless --force.
  const fs::path dir = !o.out_dir.empty() ? fs::path(o.out_dir)
                       : fs::path(freshRunDirectory(o.variants_file.empty()
                                               ? "runs/geometry-seed"
                                               : "runs/geometry-" + fs::path(o.variants_file).stem().string()));
  if (!o.out_dir.empty() && !o.force && fs::exists(dir)) {
    std::cerr << "mrknee: --out " << dir.string() << ": exists; nothing was overwritten (use --force to replace it)\n";
    return 2;
  }
  api::GeometryComparison g;
  try {
    g = api::compareGeometry(o.variants_file);
    for (const auto& w : g.warnings) std::cerr << "mrknee: warning: " << w << "\n";
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // a gait library's or the linkage's own checks
    std::cerr << "mrknee: " << (o.variants_file.empty() ? "geometry" : o.variants_file) << ": " << e.what() << "\n";
    return 2;
  }
  // Each variant's bound (before anything is written: a variant the bound cannot take is bad input).
  std::vector<Ranked> ranked;
  if (o.bound) {
    try {
      for (const auto& v : g.file.variants) {
        const api::PreparedScenario p = api::prepareScenario(v.scenario, g.file.path);
        if (!o.quiet) std::cerr << "mrknee geometry: the bound of " << v.name << "\n";
        ranked.push_back({v.name, api::computeBound(p.scenario)});
      }
    } catch (const InputError& e) {
      std::cerr << "mrknee: --bound: " << e.what() << "\n";
      return 2;
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const Ranked& a, const Ranked& b) { return a.b.replay_cost < b.b.replay_cost; });
  }
  bool plotted = true;
  for (const auto& w : api::saveGeometryComparison(dir.string(), g, &plotted))
    std::cerr << "mrknee: warning: " << w << "\n";
  if (o.bound) writeFileAtomically((dir / "bound_ranking.csv").string(), rankingCsv(ranked));
  const fs::path sweep = dir / "variants_sweep.yaml";
  if (!o.quiet) {
    std::cout << table(g.reports) << "  T: the largest braking torque over the cycle at 0 A and at Imax\n"
              << "  files in " << dir.string() << (plotted ? "" : " (no plots)") << "\n"
              << "  tracking metrics of the variants: mrknee sweep " << sweep.string() << "\n";
    if (o.bound)
      std::cout << "\nranked by the passivity bound (the best any schedule tracks on each; local optima):\n"
                << rankingTable(ranked) << "  " << (dir / "bound_ranking.csv").string() << "\n";
  }
  return 0;
}

void addGeometryCommand(CLI::App& app, std::function<int()>& action) {
  auto o = std::make_shared<GeometryOptions>();
  auto* sub = app.add_subcommand(
      "geometry", "hinge-linkage variants over the reference gait: stroke, moment arm, braking torque, toggles");
  sub->add_option("variants", o->variants_file, "variants YAML file (default: the seed's linkage alone)")
      ->check(CLI::ExistingFile);
  sub->add_option("--out", o->out_dir, "directory (default runs/geometry-<file name>, numbered if it exists)");
  sub->add_flag("--force", o->force, "write into an existing --out directory, replacing its files");
  sub->add_flag("--quiet", o->quiet, "print only warnings and errors");
  sub->add_flag("--bound", o->bound, "rank the variants by their passivity bound (mrknee bound; about 30 s each)");
  sub->callback([o, &action] { action = [o] { return geometryCommand(*o); }; });
}

}  // namespace mrknee::cli
