// The library API's sweeps, gaits, damper laws and geometry (api/mrknee.h).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "actuators/damper_law.h"
#include "api/mrknee.h"
#include "base/errors.h"
#include "gaits/gait_for.h"
#include "io/input_file.h"

namespace mrknee::api {

namespace fs = std::filesystem;

SweepOutcome sweep(const SweepRequest& r) {
  sweeps::SweepLimits limits;
  limits.how_to_allow = r.allow_large_option;
  if (r.allow_large) limits.max_conditions = SIZE_MAX;
  const sweeps::SweepSpec spec = !r.path.empty() ? sweeps::loadSweep(r.path, limits)
                                                 : sweeps::parseSweep(r.text, r.origin, r.base_dir, limits);
  SweepOutcome out;
  out.out_dir = !r.out_dir.empty() ? r.out_dir
                : !r.path.empty()  ? "runs/sweep-" + fs::path(r.path).stem().string()
                                   : "runs/sweep-" + r.origin;
  // As simulate and compare: a finished sweep is not rerun over silently.
  if (!r.resume && !r.force && fs::exists(fs::path(out.out_dir) / "sweep.yaml"))
    throw InputError(out.out_dir + ": holds a sweep already; nothing was overwritten (" + r.resume_option +
                     " to run what is missing, " + r.force_option + " to run it all again)");
  out.shard = !r.shard.empty() ? sweeps::parseShard(r.shard) : sweeps::shardFromSlurm().value_or(sweeps::Shard{});
  sweeps::SweepRunOptions o;
  o.out_dir = out.out_dir;
  o.jobs = r.jobs;
  o.shard = out.shard;
  o.resume = r.resume, o.keep_runs = r.keep_runs, o.plots = r.plots;
  o.progress = r.progress;
  // Each condition is checked as simulate checks a scenario; its warnings (a
  // stroke too short when stroke limits are reported) are the table's to show
  // (status stroke-limit), not printed per condition.
  o.prepare = [](const biomech::Scenario& s) { return prepareScenario(s).model; };
  if (r.controller) {
    o.controller = r.controller_label;
    o.run = [&r](std::shared_ptr<const biomech::ModelDescription> model) {
      PreparedScenario p{model->scenario, {}, model};
      return simulate(p, r.controller(), r.controller_label).result;
    };
  }
  out.summary = sweeps::runSweep(spec, o);
  out.results_csv = io::readInputFile((fs::path(out.out_dir) / "results.csv").string(), "sweep results");
  return out;
}

sweeps::MergeSummary mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_file,
                                 const std::function<void(const std::string&)>& warn) {
  return sweeps::mergeShards(dirs, out_file, warn);
}

bound::BoundResult computeBound(const biomech::Scenario& resolved, const bound::BoundProgress& progress) {
  return bound::computeBound(resolved, progress);
}

double boundCostOfRun(const bound::BoundResult& b, const biomech::RunResult& run) {
  return bound::costOfRun(b.scenario, run);
}

biomech::ResolvedGait scenarioGait(const biomech::Scenario& s) { return biomech::resolveGait(s); }

biomech::ResolvedGait resolveGait(const GaitRequest& g, std::string* warning) {
  // In the words of both callers (`gait show --speed`, Python's gait(speed=)):
  // a speed or incline only the library uses is refused, not silently ignored.
  const GaitRequest defaults;
  if (g.name != "library" && (g.speed_mps != defaults.speed_mps || g.incline_deg != defaults.incline_deg))
    throw InputError(fmt::format("{}: speed {} m/s, incline {} deg: only the gait library is interpolated at a speed "
                                 "and incline; {} is a gait of its own speed and incline",
                                 g.name, g.speed_mps, g.incline_deg, g.name));
  if (g.name == "library" && !g.extrapolate) {
    try {
      gaits::gaitFor(g.speed_mps, g.incline_deg);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("library: ") + e.what());
    }
  }
  biomech::Scenario s;
  const bool is_file = g.name.find('/') != std::string::npos || g.name.find('.') != std::string::npos;
  (is_file ? s.gait.file : s.gait.source) = g.name;
  s.gait.speed_mps = g.speed_mps;
  s.gait.incline_deg = g.incline_deg;
  s.gait.extrapolate = g.extrapolate;
  // As walking resolves it: the gait's own stride time (the bench plays 1 s),
  // at the incline asked for rather than the terrain's.
  s.mode = biomech::Mode::Walk;
  s.gait.follow_terrain = false;
  s.gait.cycle_s = g.cycle_s;
  return biomech::resolveGait(s, warning);
}

namespace {
void sameLengths(size_t a, size_t b, size_t c, const char* names) {
  if (a != b || b != c) throw InputError(std::string(names) + ": expected arrays of one length (broadcast them first)");
}
// Every value a finite number: a NaN would come back as a NaN force or a
// current that looks like a result.
void finite(const std::vector<double>& xs, const char* name) {
  for (size_t k = 0; k < xs.size(); ++k)
    if (!std::isfinite(xs[k])) throw InputError(fmt::format("{}: expected finite numbers, found {} at index {}", name, xs[k], k));
}
void memoryless(const actuators::DamperParams& d) {
  if (d.model == actuators::DamperModel::BoucWen)
    throw InputError("key damper.model: bouc-wen has memory, so its force at a point is not defined; "
                     "use `mrknee damper curve` for its force along a motion");
}
}  // namespace

std::vector<double> damperForces(const biomech::Scenario& s, const std::vector<double>& current_a,
                                 const std::vector<double>& x_mm, const std::vector<double>& v_mm_s) {
  sameLengths(current_a.size(), x_mm.size(), v_mm_s.size(), "current_a, x_mm, v_mm_s");
  biomech::validate(s);
  memoryless(s.damper);
  finite(current_a, "current_a"), finite(x_mm, "x_mm"), finite(v_mm_s, "v_mm_s");
  // The law is fitted over the coil's range (Zuo et al. 2021, Table 4: 0 to 2 A); outside it the
  // force is an extrapolation the damper cannot give (damper.i_max_a, as the controllers clamp to it).
  for (size_t k = 0; k < current_a.size(); ++k)
    if (current_a[k] < 0 || current_a[k] > s.damper.i_max_a)
      throw InputError(fmt::format("current_a: expected 0 to {} A (damper.i_max_a), found {} at index {}",
                                   s.damper.i_max_a, current_a[k], k));
  std::vector<double> f(current_a.size());
  for (size_t k = 0; k < f.size(); ++k) f[k] = actuators::damperForce(s.damper, current_a[k], x_mm[k], v_mm_s[k]);
  return f;
}

DamperCurrents damperCurrents(const biomech::Scenario& s, const std::vector<double>& force_n,
                              const std::vector<double>& x_mm, const std::vector<double>& v_mm_s) {
  sameLengths(force_n.size(), x_mm.size(), v_mm_s.size(), "force_n, x_mm, v_mm_s");
  biomech::validate(s);
  memoryless(s.damper);
  finite(force_n, "force_n"), finite(x_mm, "x_mm"), finite(v_mm_s, "v_mm_s");
  DamperCurrents out;
  for (size_t k = 0; k < force_n.size(); ++k) {
    const actuators::InverseResult r = actuators::damperInverse(s.damper, force_n[k], x_mm[k], v_mm_s[k]);
    out.current_a.push_back(r.current_a);
    out.reachable.push_back(r.reachable);
  }
  return out;
}

LinkageCurve linkageCurve(const biomech::Scenario& s, const std::vector<double>& knee_deg) {
  biomech::validate(s);
  const geometry::Stations st = geometry::stationsOf(s.linkage);
  LinkageCurve c;
  for (double k : knee_deg) {
    const geometry::DamperKinematics d = geometry::damperKinematics(st, k * M_PI / 180.0);
    c.knee_deg.push_back(k);
    c.length_m.push_back(d.length_m);
    c.moment_arm_m.push_back(d.moment_arm_m);
  }
  return c;
}

namespace {
GeometryComparison analyzed(io::VariantsFile f) {
  GeometryComparison g{std::move(f), {}, {}};
  for (const auto& v : g.file.variants) {
    std::string warning;
    g.reports.push_back(studies::analyzeScenarioVariant(v, &warning));
    if (!warning.empty()) g.warnings.push_back(warning);
  }
  for (const auto& r : g.reports)
    for (const std::string& w : {geometry::toggleWarning(r), geometry::strokeWarning(r)})
      if (!w.empty()) g.warnings.push_back(w);
  return g;
}
}  // namespace

GeometryComparison compareGeometry(const std::string& variants_file) {
  return analyzed(variants_file.empty() ? io::seedVariants() : io::loadVariantsFile(variants_file));
}

GeometryComparison compareGeometry(const biomech::Scenario& s) { return analyzed(io::scenarioVariant(s)); }

std::vector<std::string> saveGeometryComparison(const std::string& dir, const GeometryComparison& g, bool* plotted) {
  return studies::writeGeometryStudy(dir, g.file, g.reports, plotted);
}

std::string geometrySummaryCsv(const GeometryComparison& g) { return studies::geometrySummaryCsv(g.reports); }
std::string geometryCurvesCsv(const GeometryComparison& g) { return studies::geometryCurvesCsv(g.reports); }

std::vector<std::reference_wrapper<const gaits::GaitCurves>> builtinGaits() { return gaits::builtinGaits(); }
gaits::GaitForRange gaitLibraryRange() { return gaits::gaitForRange(); }
std::string seedGaitName() { return gaits::kSeedGaitName; }

GaitSines fitGaitSines(const biomech::ResolvedGait& g, const std::string& name) {
  // The seed's eq. 1-2: theta = sum a1 sin(a2 w t + a3), read with w t = 2 pi t / T
  // (one cycle of 1 s at 1 Hz), fitted to theta1 and theta2 over 101 samples.
  // The seed's own gait is already of this form: its samples are the sums
  // themselves (not their Fourier projection, which does not close at 0/100 %),
  // and the fit starts from its Table 2 (read with w = 2 pi rad/s, x = 2 pi t as
  // here), not from a Fourier fit whose free frequencies run away on it.
  const bool seed = name == gaits::kSeedGaitName;
  const gaits::SumOfSinesGait table2 = gaits::zuo2021Table2(gaits::SeedTimeReading::kOmegaTwoPi);
  std::vector<double> x, thigh, shank;
  for (int i = 0; i <= 100; ++i) {
    const double p = i / 100.0;
    x.push_back(2 * M_PI * p);
    thigh.push_back(seed ? table2.thigh(p).value : g.curves.thigh_deg.value(p));
    shank.push_back(seed ? table2.shank(p).value : g.curves.thigh_deg.value(p) - g.curves.knee_deg.value(p));
  }
  return {gaits::fitSumOfSines(x, thigh, 6, 2 * M_PI, seed ? &table2.theta1_deg : nullptr),
          gaits::fitSumOfSines(x, shank, 6, 2 * M_PI, seed ? &table2.theta2_deg : nullptr)};
}

}  // namespace mrknee::api
