#include "cli/damper_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "api/files.h"
#include "api/keys.h"
#include "api/mrknee.h"
#include "api/plots.h"
#include "base/errors.h"
#include "base/version.h"

namespace mrknee::cli {

using namespace api;
using io::DamperRecord;
using io::PlotError;
using io::PlotSeries;
using io::PlotSpec;

namespace {

biomech::Scenario scenarioOf(const std::string& file, const std::vector<std::string>& sets) {
  biomech::Scenario s = file.empty() ? biomech::Scenario{} : loadScenario(file);
  for (const auto& set : sets) applySet(s, set);
  return s;
}

actuators::DamperModel modelNamed(const std::string& name, const std::string& option) {
  try {
    return api::damperModelNamed(name);
  } catch (const std::invalid_argument& e) {
    throw InputError(option + ": " + e.what());
  }
}

void plotCurves(const DamperCurveOptions& o, const api::DamperTest& r, const std::string& model, const std::string& dir) {
  PlotSpec fx{fmt::format("{} damper, {} mm, {} Hz: force against displacement (last cycle)", model, o.amplitude_mm,
                          o.frequency_hz),
              "displacement (mm)", "force (N, + resists lengthening)", {}};
  PlotSpec fv = fx;
  fv.title = fmt::format("{} damper, {} mm, {} Hz: force against velocity (last cycle)", model, o.amplitude_mm,
                         o.frequency_hz);
  fv.xlabel = "velocity (mm/s)";
  for (size_t c = 0; c < r.starts.size(); ++c) {
    const size_t end = c + 1 < r.starts.size() ? r.starts[c + 1] : r.force_n.size();
    const size_t from = end - o.samples_per_cycle - (c + 1 < r.starts.size() ? 0 : 1);
    PlotSeries a{fmt::format("{:.2f} A", o.currents[c]), {}, {}}, b = a;
    for (size_t k = from; k < end; ++k) {
      a.x.push_back(r.motion.x_mm[k]);
      a.y.push_back(r.force_n[k]);
      b.x.push_back(r.motion.v_mm_s[k]);
      b.y.push_back(r.force_n[k]);
    }
    fx.series.push_back(a);
    fv.series.push_back(b);
  }
  api::plotLines(fx, dir + "/force_displacement");
  api::plotLines(fv, dir + "/force_velocity");
}

// The fitted law as a scenario's damper section: every key of the model below
// damper.<model>., the fitted ones with their standard errors as comments.
std::string damperSection(const DamperIdentifyOptions& o, const actuators::IdentifyResult& r,
                          const actuators::DamperMotion& m, const std::vector<int>& lines, size_t levels) {
  biomech::Scenario s;
  s.damper = r.damper;
  const std::string model = api::damperModelName(r.damper.model);
  const std::string prefix = "damper." + std::string(model == "bouc-wen" ? "bouc_wen" : model) + ".";
  std::string y = fmt::format(
      "# mrknee {} damper identify {} --model {}{}{}\n"
      "# {} rows, {} current levels; residual RMS {:.4g} N, worst error {:.4g} N at line {} (t = {:.4f} s, I = {:.3f} A)\n"
      "# +/- values: standard errors from s^2 (J^T J)^-1 at the optimum. Paste into a scenario file.\n",
      kVersion, std::filesystem::path(o.data_file).filename().string(), model,
      model == "sigmoid" ? " --current-dependence " + o.current_dependence : "", std::string(o.fit_shape ? " --fit-shape" : "") + (o.joint_only ? " --joint-only" : ""),
      m.size(), levels, r.rms_n,
      r.max_abs_n, lines[r.worst_row], m.t_s[r.worst_row], m.current_a[r.worst_row]);
  y += fmt::format("damper:\n  model: {}\n  {}:\n", model, prefix.substr(7, prefix.size() - 8));
  for (const auto& def : api::scenarioKeys()) {
    if (def.key.rfind(prefix, 0) != 0) continue;
    const std::string name = def.key.substr(prefix.size());
    const biomech::KeyValue v = def.get(s);
    std::string text = api::formatValue(v);
    if (const auto* d = std::get_if<double>(&v)) text = fmt::format("{:.10g}", *d);
    std::string note = def.doc;
    for (const auto& f : r.values)
      if (f.key == prefix.substr(7) + name) note = fmt::format("+/- {:.3g}", f.std_error);
    y += fmt::format("    {}: {}  # {}\n", name, text, note);
  }
  return y;
}

// Values not to take at face value: held at a range's end (the data asked for
// more), or with a standard error as large as the value (the data do not fix it).
void warnUntrusted(const std::string& file, const actuators::IdentifyResult& r) {
  auto check = [&file](const std::vector<actuators::FittedValue>& vs, const std::string& where) {
    std::string held, loose;
    for (const auto& v : vs) {
      if (v.at_bound) held += fmt::format("{}{} = {:.6g}", held.empty() ? "" : ", ", v.key, v.value);
      else if (!std::isfinite(v.std_error) || v.std_error >= std::abs(v.value))
        loose += fmt::format("{}{} = {:.6g} +/- {:.3g}", loose.empty() ? "" : ", ", v.key, v.value, v.std_error);
    }
    if (!held.empty())
      std::cerr << fmt::format("mrknee: warning: {}: {}held at the end of its range (the data ask for more): {}\n", file,
                               where, held);
    if (!loose.empty())
      std::cerr << fmt::format("mrknee: warning: {}: {}not determined by the data (standard error >= value): {}\n", file,
                               where, loose);
  };
  for (const auto& l : r.levels) check(l.values, fmt::format("level {:.3f} A: ", l.current_a));
  check(r.values, "joint fit: ");
}

std::string report(const actuators::IdentifyResult& r, const DamperRecord& rec) {
  std::string t = r.levels.empty() ? "" : fmt::format("Per current level ({} levels):\n", r.levels.size());
  for (const auto& l : r.levels) {
    t += fmt::format("  {:6.3f} A, {:5} rows: RMS {:8.4g} N, worst {:8.4g} N{}\n", l.current_a, l.rows, l.rms_n,
                     l.max_abs_n, l.converged ? "" : "  (did not converge)");
    for (const auto& v : l.values) t += fmt::format("      {:<18} {:>12.6g} +/- {:.3g}\n", v.key, v.value, v.std_error);
  }
  if (!r.lines.empty())
    t += "Across currents, from the levels (lines; averages of the constants, as the seed's section 3.3):\n";
  for (const auto& v : r.lines) t += fmt::format("  {:<32} {:>12.6g}\n", v.key, v.value);
  t += "Joint fit over the whole record (the values written):\n";
  for (const auto& v : r.values) t += fmt::format("  {:<32} {:>12.6g} +/- {:.3g}\n", v.key, v.value, v.std_error);
  const size_t w = r.worst_row;
  t += fmt::format("Residual RMS {:.4g} N, worst error {:.4g} N at line {} (t = {:.4f} s, x = {:.3f} mm, I = {:.3f} A){}\n",
                   r.rms_n, r.max_abs_n, rec.line[w], rec.motion.t_s[w], rec.motion.x_mm[w], rec.motion.current_a[w],
                   r.converged ? "" : "\nwarning: the joint fit did not converge");
  return t;
}

}  // namespace

int damperCurveCommand(const DamperCurveOptions& o) {
  try {
    biomech::Scenario s = scenarioOf(o.scenario_file, o.sets);
    if (!o.model.empty()) s.damper.model = modelNamed(o.model, "--model");
    if (o.table4 && s.damper.model != actuators::DamperModel::Sigmoid)
      throw InputError("--table4: the Table 4 rows are sigmoid parameters (--model sigmoid)");
    if (!(o.amplitude_mm > 0) || !(o.frequency_hz > 0) || o.cycles < 1 || o.samples_per_cycle < 8 || o.currents.empty())
      throw InputError("--amplitude-mm, --frequency-hz: positive; --cycles >= 1; --samples >= 8; --currents not empty");
    for (double i : o.currents)
      if (!(i >= 0 && i <= s.damper.i_max_a))
        throw InputError(fmt::format("--currents: {} A is outside [0, damper.i_max_a = {}]", i, s.damper.i_max_a));
    const api::DamperTest r = api::damperTest(s.damper, o);
    const std::string csv = damperRecordCsv(r.motion, r.force_n);
    if (o.out_dir.empty()) {
      std::cout << csv;
      return 0;
    }
    if (std::filesystem::exists(o.out_dir) && !o.force)
      throw InputError("--out " + o.out_dir + ": exists; nothing was overwritten (use --force to replace it)");
    std::filesystem::create_directories(o.out_dir);
    writeFileAtomically(o.out_dir + "/curve.csv", csv);
    const std::string model = o.table4 ? "Table 4 rows" : api::damperModelName(s.damper.model);
    try {
      plotCurves(o, r, model, o.out_dir);
    } catch (const PlotError& e) {
      std::cerr << "mrknee: warning: " << e.what() << "\n";
    }
    std::cout << fmt::format("{} damper test, {} mm, {} Hz, {} currents: {}/curve.csv, force_displacement.png/.svg, "
                             "force_velocity.png/.svg\n",
                             model, o.amplitude_mm, o.frequency_hz, o.currents.size(), o.out_dir);
    return 0;
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << locateKeyError(o.scenario_file, e.what()) << "\n";
    return 2;
  }
}

int damperIdentifyCommand(const DamperIdentifyOptions& o) {
  DamperRecord rec;
  actuators::IdentifyOptions opt;
  try {
    rec = readDamperRecord(o.data_file);
    opt.start = scenarioOf(o.scenario_file, {}).damper;
    opt.model = modelNamed(o.model, "--model");
    if (o.current_dependence != "linear" && o.current_dependence != "saturating")
      throw InputError("--current-dependence: expected linear or saturating, found " + o.current_dependence);
    opt.fm_dependence = o.current_dependence == "saturating" ? actuators::CurrentDependence::Saturating
                                                             : actuators::CurrentDependence::Linear;
    opt.current_tolerance_a = o.current_tolerance_a;
    opt.fit_shape = o.fit_shape;
    opt.joint_only = o.joint_only;
    // The fit stays inside the ranges simulate accepts (biomech/scenario_keys.cpp).
    opt.bounds = [](const std::string& key, double& lo, double& hi) {
      const biomech::KeyDef* def = api::findKey("damper." + key);
      if (!def || def->kind != biomech::KeyKind::Real) return false;
      lo = def->min, hi = def->max;
      return true;
    };
    if (opt.model == actuators::DamperModel::BoucWen && !rec.has_time)
      throw InputError(o.data_file + ": column time_s: missing; the Bouc-Wen law has memory and needs the time");
  } catch (const InputError& e) {
    std::cerr << "mrknee: " << e.what() << "\n";
    return 2;
  }
  actuators::IdentifyResult r;
  try {
    r = api::identifyDamper(rec.motion, rec.force_n, opt);
  } catch (const std::invalid_argument& e) {
    std::cerr << "mrknee: " << o.data_file << ": " << e.what() << "\n";
    return 2;
  }
  for (const auto& v : r.values)
    if (!std::isfinite(v.value)) {
      std::cerr << "mrknee: " << o.data_file << ": the fit diverged (" << v.key << " is not finite)\n";
      return 3;
    }
  warnUntrusted(o.data_file, r);
  const std::string section = damperSection(o, r, rec.motion, rec.line, r.levels.size());
  if (!o.quiet) std::cout << report(r, rec);
  if (o.out_file.empty()) {
    std::cout << section;
  } else {
    writeFileAtomically(o.out_file, section);
    if (!o.quiet) std::cout << "damper section written to " << o.out_file << "\n";
  }
  return 0;
}

void addDamperCommand(CLI::App& app, std::function<int()>& action) {
  auto* damper = app.add_subcommand("damper", "damper laws: test curves and identification from measured data");
  damper->require_subcommand(1);
  auto c = std::make_shared<DamperCurveOptions>();
  auto* curve = damper->add_subcommand("curve", "force against displacement and velocity in a sinusoidal test (Fig. 9, 12)");
  curve->add_option("scenario", c->scenario_file, "take the damper keys from this scenario")->check(CLI::ExistingFile);
  curve->add_option("--set", c->sets, "override a key: --set damper.tau_s=0.005 (repeatable)");
  curve->add_option("--model", c->model, "sigmoid | bingham | bouc-wen (default: the scenario's damper.model)");
  curve->add_option("--amplitude-mm", c->amplitude_mm, "displacement amplitude (default 15, the seed's)");
  curve->add_option("--frequency-hz", c->frequency_hz, "frequency (default 1, the seed's)");
  curve->add_option("--currents", c->currents, "comma-separated currents in A (default Table 4's)")->delimiter(',');
  curve->add_option("--cycles", c->cycles, "cycles per current (default 3; the plots show the last)");
  curve->add_option("--samples", c->samples_per_cycle, "samples per cycle (default 200)");
  curve->add_flag("--table4", c->table4, "each current with its own Table 4 row instead of the lines");
  curve->add_option("--noise-n", c->noise_n, "Gaussian noise on the force, standard deviation (N)");
  curve->add_option("--seed", c->seed, "seed of the noise");
  curve->add_option("--out", c->out_dir, "directory for curve.csv and the plots (default: the CSV on stdout)");
  curve->add_flag("--force", c->force, "replace an existing --out directory's files");
  curve->callback([c, &action] { action = [c] { return damperCurveCommand(*c); }; });

  auto i = std::make_shared<DamperIdentifyOptions>();
  auto* identify = damper->add_subcommand("identify", "fit a damper law to a test rig's record (README: Damper models)");
  identify->add_option("data", i->data_file, "CSV: time_s, displacement_mm, velocity_mm_s, current_A, force_N")
      ->required()
      ->check(CLI::ExistingFile);
  identify->add_option("--model", i->model, "sigmoid | bingham | bouc-wen (default sigmoid)");
  identify->add_option("--current-dependence", i->current_dependence, "sigmoid's Fm: linear | saturating (default linear)");
  identify->add_option("--scenario", i->scenario_file, "start values and fixed parameters from this scenario")
      ->check(CLI::ExistingFile);
  identify->add_option("--current-tolerance-a", i->current_tolerance_a, "rows within this current form one level (0.01)");
  identify->add_flag("--fit-shape", i->fit_shape, "also fit Bingham's v_s, Bouc-Wen's k0, gamma and beta (joint stage)");
  identify->add_flag("--joint-only", i->joint_only,
                     "skip the per-level fits (a current that varies continuously); start from --scenario");
  identify->add_option("--out", i->out_file, "write the damper section to this YAML file");
  identify->add_flag("--quiet", i->quiet, "print no report");
  identify->callback([i, &action] { action = [i] { return damperIdentifyCommand(*i); }; });
}

}  // namespace mrknee::cli
