// mrknee's library API: what the command line and the Python module both call.
//
// Contracts:
// - Bad input (an unknown key, a value out of its range, a file that cannot be
//   read) throws biomech::InputError whose text names the key (and for a file,
//   its path and line); nothing is written.
// - prepareScenario() is the one place a scenario is checked and resolved
//   (validated, its stroke checked against the gait, its mode's defaults filled
//   in); simulate() runs a prepared scenario.
// - A simulation that fails (a fall, a stroke limit as an error, divergence)
//   does not throw: the Simulation comes back with result.complete false and
//   the time series up to the failure.
// - simulate(), sweep() and the pure functions (gaits, damper laws, geometry)
//   may run on several threads at once: runs share no mutable state
//   (docs/ARCHITECTURE.md, "Style to follow"; tested from Python). render() makes
//   its own OSMesa context per call; it is not tested concurrently.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bound/bound.h"
#include "actuators/identify.h"
#include "biomech/run.h"
#include "biomech/scenario.h"
#include "studies/geometry_study.h"
#include "controllers/external_law.h"
#include "studies/sweeps/engine.h"
#include "viz/viz.h"

namespace mrknee::api {

// ---- Scenarios and runs ---------------------------------------------------------

struct PreparedScenario {
  biomech::Scenario scenario;         // resolved: what the run uses and scenario.yaml records
  std::vector<std::string> warnings;  // e.g. a stroke too short for the gait (when stroke limits are not errors)
  // The resolved description simulate() runs (its scenario is `scenario`); null
  // in a PreparedScenario built by hand, which simulate() then resolves itself.
  std::shared_ptr<const biomech::ModelDescription> model;
};

// `origin` names the scenario's file for the messages ("" when built in code).
PreparedScenario prepareScenario(const biomech::Scenario& s, const std::string& origin = "");

struct Simulation {
  biomech::Scenario scenario;  // resolved
  biomech::RunResult result;
  std::string start_utc;  // run.json's start time
};

Simulation simulate(const PreparedScenario& p);

// The same with an outside controller (controllers/external_law.h: Python's
// controller=) in place of the scenario's controller.type, which scenario.yaml
// still records; `label` names it in the plots' titles (RunResult::law_label).
// Its wanted torques go through the scenario's controller.inverse, its currents
// the coil's clamp, as the built-in laws'. It is reset before the run and called
// on the calling thread, once per sample. A controller that fails ends the run
// (RunResult::complete false, failure "at t = ... s: the controller failed: ...").
Simulation simulate(const PreparedScenario& p, std::shared_ptr<controllers::ExternalController> controller,
                    const std::string& label);

// Simulates each prepared scenario on up to `jobs` threads (base/parallel.h),
// the results in the same order (compare's controllers). A failed simulation is
// a result; an exception stops the rest and is rethrown once all have stopped.
std::vector<Simulation> simulateAll(const std::vector<PreparedScenario>& ps, int jobs);

// The run directory the command line writes (timeseries.csv, metrics.json,
// run.json, scenario.yaml, motion.mot, plots/), all at once. An existing dir
// without overwrite is InputError, naming how the caller replaces it
// (overwrite_option: "--force", or Python's "overwrite=True").
void saveRun(const Simulation& sim, const std::string& dir, bool overwrite, bool plots = true,
             const std::string& overwrite_option = "--force");

// ---- Files (io/) ----------------------------------------------------------------

// A scenario file over the defaults; InputError names the file, line and key.
biomech::Scenario loadScenario(const std::string& path);
// One `key=value` (the value in YAML syntax) over s, as --set applies it;
// errors read "ORIGIN: key K: ..." (origin "": "key K: ...", as Python's).
void applySet(biomech::Scenario& s, const std::string& assignment, const std::string& origin = "--set");
// The scenario as a scenario file: every key with its help, and the program version.
std::string scenarioYaml(const biomech::Scenario& s);
// The texts of a run directory's timeseries.csv, metrics.json and run.json.
std::string timeseriesCsv(const biomech::RunResult& r);
// timeseries.csv's columns as the run's doubles (not the file's rounded text),
// under the file's names; gait_event (whole-cycle walking) as text.
struct Timeseries {
  std::vector<std::string> names;
  std::vector<std::vector<double>> numbers;  // per name; empty for gait_event
  std::vector<std::string> gait_event;
};
Timeseries timeseries(const biomech::RunResult& r);
std::string metricsJson(const Simulation& sim);
std::string runJson(const Simulation& sim);

// ---- Sweeps (sweeps/) -----------------------------------------------------------

struct SweepRequest {
  // The sweep file, or (when path is "") its YAML text, whose `base:` is then
  // relative to base_dir. origin names the text in messages.
  std::string path, text, origin = "sweep", base_dir = ".";
  // "" = runs/sweep-<file stem> (runs/sweep-<origin> for text), as `mrknee sweep`.
  std::string out_dir;
  int jobs = 0;       // 0: the hardware threads
  std::string shard;  // "K/N"; "" = from SLURM_ARRAY_TASK_* when set, else the whole sweep
  // resume: run only the conditions DIR/conditions/ lacks. Without resume or
  // force, a DIR that holds a sweep already is refused (InputError), as the
  // command line refuses it; force runs every condition again.
  bool resume = false, force = false, keep_runs = false, plots = true;
  // More conditions than sweeps::kLargeSweepConditions are refused without it.
  bool allow_large = false;
  // How the caller spells resume, force and allow_large, for the messages
  // (the command line's flags; Python passes its arguments' names).
  std::string resume_option = "--resume", force_option = "--force", allow_large_option = "--allow-large";
  // Called after each condition (sweeps::SweepRunOptions::progress).
  std::function<void(size_t done, size_t total, bool ok)> progress;
  // An outside controller in place of every condition's controller.type, run
  // as simulate(p, controller, label) runs one (Python's sweep(controller=)).
  // Called once per condition, on the worker thread about to run it, which also
  // lets the instance go when the run ends: each call gives that condition's
  // own instance, never one another run is using.
  // controller_label names it: results.csv's `controller` column, the
  // sweep_hash (sweeps::SweepRunOptions::controller) and the kept runs' plots.
  std::function<std::shared_ptr<controllers::ExternalController>()> controller;
  std::string controller_label = "outside controller";
};

struct SweepOutcome {
  sweeps::SweepSummary summary;
  sweeps::Shard shard;
  std::string out_dir;      // where sweep.yaml, conditions/ and results.csv are
  std::string results_csv;  // results.csv's text: the shard's conditions in id order
};

// Runs the sweep as `mrknee sweep` does (the same files, byte for byte). A
// failing or invalid condition is a row of the table (status fell/failed/invalid),
// not an exception; bad input (the file, a key, --shard, DIR) throws InputError.
SweepOutcome sweep(const SweepRequest& r);

// The shard directories of one sweep merged into the results.csv one unsharded
// run would have written (sweeps::mergeShards); warnings go to `warn`.
sweeps::MergeSummary mergeSweeps(const std::vector<std::string>& dirs, const std::string& out_file = "",
                                 const std::function<void(const std::string&)>& warn = {});

// ---- The passivity bound (bound/) ------------------------------------------------

// The best any current schedule does on a resolved scenario (the
// PreparedScenario's), replayed through the Simbody plant (README "The bound").
// Throws InputError for a scenario the bound cannot take (e.g. walking).
bound::BoundResult computeBound(const biomech::Scenario& resolved, const bound::BoundProgress& progress = {});
// The bound's cost (deg^2 s) of a run of the scenario the bound was computed for.
double boundCostOfRun(const bound::BoundResult& b, const biomech::RunResult& run);

// ---- Gaits (gaits/) -------------------------------------------------------------

struct GaitRequest {
  std::string name;  // a built-in, zuo2021-table2, library, or a gait file (a name with '/' or '.')
  double speed_mps = 1.16, incline_deg = 0.0;  // library only
  bool extrapolate = false;                    // library: clamp outside the data with a warning
  double cycle_s = 0;  // a gait-percent file's stride time (0 = the gait's own)
};

// The gait as a walking scenario resolves it (its own stride time, at the
// incline asked for), as `mrknee gait show` prints it. Throws InputError (or
// std::invalid_argument from the gait library) naming what is wrong.
biomech::ResolvedGait resolveGait(const GaitRequest& g, std::string* warning = nullptr);
// The gait a scenario's run follows (its gait.* keys resolved, biomech::resolveGait).
biomech::ResolvedGait scenarioGait(const biomech::Scenario& s);
// The built-in gaits (`mrknee gait list`), the library's speed and incline range,
// and the name of the seed's own gait (eq. 1-2 with Table 2).
std::vector<std::reference_wrapper<const gaits::GaitCurves>> builtinGaits();
gaits::GaitForRange gaitLibraryRange();
std::string seedGaitName();
// The seed's six-sine form (eq. 1-2, Table 2 layout) refitted to gait g's thigh
// and shank angles over 101 samples, x = 2 pi t / T (`mrknee gait sines`). The
// seed's own gait (name seedGaitName()) is fitted to its sums, from its Table 2.
struct GaitSines {
  gaits::SumOfSinesFit thigh, shank;
};
GaitSines fitGaitSines(const biomech::ResolvedGait& g, const std::string& name);

// ---- Damper laws (actuators/) ---------------------------------------------------

// The force (N, + resisting lengthening) of the scenario's damper law
// (damper.model and its parameters) at each (current A, displacement mm from
// the reference length, velocity mm/s); the three vectors have one length.
// A current outside [0, damper.i_max_a] or a value that is not a finite number
// is InputError naming the argument and the index. Bouc-Wen has memory: a
// force at a point is not defined, so InputError (use `mrknee damper curve`
// for it along a motion).
std::vector<double> damperForces(const biomech::Scenario& s, const std::vector<double>& current_a,
                                 const std::vector<double>& x_mm, const std::vector<double>& v_mm_s);

// The controller's inverse at each point: the current in [0, damper.i_max_a]
// giving the force, and whether any current does (actuators::damperInverse).
// A value that is not a finite number is InputError naming the argument.
struct DamperCurrents {
  std::vector<double> current_a;
  std::vector<bool> reachable;
};
DamperCurrents damperCurrents(const biomech::Scenario& s, const std::vector<double>& force_n,
                              const std::vector<double>& x_mm, const std::vector<double>& v_mm_s);

// The seed's damper test (Fig. 9 and 12): sinusoidal strokes, one test per
// current, one after the other, and the force of a law along them.
struct DamperTestRequest {
  double amplitude_mm = 15, frequency_hz = 1;                 // the seed's test (Fig. 9)
  std::vector<double> currents{0, 0.4, 0.8, 1.2, 1.6, 2.0};  // Table 4's
  int cycles = 3, samples_per_cycle = 200;
  bool table4 = false;  // each current with its own Table 4 row (sigmoid)
  double noise_n = 0;   // Gaussian noise on the force (synthetic test data)
  long long seed = 1;
};
struct DamperTest {
  actuators::DamperMotion motion;
  std::vector<double> force_n;
  std::vector<size_t> starts;  // the first sample of each current's test
};
// The test of damper d (its law, any model; Bouc-Wen integrated along the
// motion). InputError for a --table4 current without a Table 4 row.
DamperTest damperTest(const actuators::DamperParams& d, const DamperTestRequest& r);
// The largest and smallest force of one test (simulate's summary table).
actuators::ForceExtremes damperTestExtremes(const actuators::DamperParams& d, double current_a, double amplitude_mm,
                                            double frequency_hz);
// A law fitted to a test record (`mrknee damper identify`); std::invalid_argument
// for a record the fit cannot use.
actuators::IdentifyResult identifyDamper(const actuators::DamperMotion& m, const std::vector<double>& force_n,
                                         const actuators::IdentifyOptions& o);
// A damper model by its word (sigmoid, bingham, bouc-wen; std::invalid_argument
// naming them for another), and back.
actuators::DamperModel damperModelNamed(const std::string& name);
std::string damperModelName(actuators::DamperModel m);

// ---- Geometry (geometry/) -------------------------------------------------------

// The scenario's linkage at each knee flexion (deg): damper length |BD| and the
// moment arm dl/dphi (m), from geometry::damperKinematics (MODEL.md "Hinge linkage").
struct LinkageCurve {
  std::vector<double> knee_deg, length_m, moment_arm_m;
};
LinkageCurve linkageCurve(const biomech::Scenario& s, const std::vector<double>& knee_deg);

// The geometry comparison of `mrknee geometry`: the variants of a variants file
// ("" = the seed's linkage alone) over their gaits. Warnings: the gaits'
// resolution, toggles and strokes too short (geometry::toggleWarning, strokeWarning).
struct GeometryComparison {
  io::VariantsFile file;
  std::vector<geometry::VariantReport> reports;
  std::vector<std::string> warnings;
};
GeometryComparison compareGeometry(const std::string& variants_file);
// The same for one scenario (one variant, named as the scenario).
GeometryComparison compareGeometry(const biomech::Scenario& s);

// Writes DIR/geometry.csv, curves.csv, variants_sweep.yaml and the plots, as
// `mrknee geometry` does; returns warnings (no gnuplot), *plotted whether the
// plots were made.
std::vector<std::string> saveGeometryComparison(const std::string& dir, const GeometryComparison& g,
                                                bool* plotted = nullptr);
// The comparison's geometry.csv and curves.csv as text (Python's compare_geometry).
std::string geometrySummaryCsv(const GeometryComparison& g);
std::string geometryCurvesCsv(const GeometryComparison& g);

// ---- Rendering (viz/) -----------------------------------------------------------

struct RenderRequest {
  double at_percent = -1;   // a frame at this gait percent of `cycle`; < 0: the peak knee flexion
  int strobe = 0;           // > 0: one picture of this many instants (the swing by default)
  double from_percent = -1, to_percent = -1;  // the strobe's span (default toe-off to 100 %)
  int cycle = 0;            // 1-based; 0 = the last
  int width = 1280, height = 720, samples = 4;
  std::string view = "side", background = "#ffffff";
  bool overlay = true, ghost = true, markers = true;
};

// A picture of a recorded run, as `mrknee render` draws it (OSMesa, headless):
// rows from the top, RGBA. Throws InputError for instants the run does not
// have and bad render.* keys, std::runtime_error without OpenGL.
viz::Image render(const Simulation& sim, const RenderRequest& r);

}  // namespace mrknee::api
