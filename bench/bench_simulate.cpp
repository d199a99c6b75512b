// Speed of the default scenario and of its variants, to find where the time
// goes (docs/ARCHITECTURE.md, "Platform facts" 3: about 23x real time with a 1 kHz controller).
// VsReference/* puts every integrator side by side with RK-Merson at 1e-8.
// Run: build/bench/mrknee_bench  (one core; reports realtime_factor).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "biomech/fixed_step.h"
#include "biomech/knee_model.h"
#include "biomech/noise_floor.h"
#include "biomech/run.h"
#include "biomech/simbody_build.h"

using namespace mrknee;

namespace {
// Process CPU time: on the 2 shared cores another job's load stretches wall
// time but not this. run() is single-threaded.
double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

biomech::RunResult runScenario(benchmark::State& st, const biomech::Scenario& s) {
  double simulated = 0, wall = 0, cpu = 0, realizations = 0;
  biomech::RunResult last;
  for (auto _ : st) {
    const double c0 = cpuSeconds();
    last = biomech::run(s);
    cpu += cpuSeconds() - c0;
    if (!last.complete) st.SkipWithError(last.failure.c_str());
    simulated += last.simulated_s;
    wall += last.wall_s;
    realizations += static_cast<double>(last.realizations);
  }
  st.counters["realtime_factor"] = simulated / wall;
  st.counters["realtime_factor_cpu"] = simulated / cpu;
  st.counters["realizations_per_sim_ms"] = realizations / (simulated * 1e3);
  st.counters["us_per_realization"] = 1e6 * wall / realizations;
  return last;
}

biomech::Scenario base() {
  biomech::Scenario s;
  s.sim.cycles = 3;
  return s;
}
}  // namespace

static void DefaultScenario(benchmark::State& st) { runScenario(st, base()); }
BENCHMARK(DefaultScenario)->Unit(benchmark::kMillisecond);

static void ConstantCurrent1kHz(benchmark::State& st) {
  auto s = base();
  s.controller.type = "constant";
  runScenario(st, s);
}
BENCHMARK(ConstantCurrent1kHz)->Unit(benchmark::kMillisecond);

static void Sosmc200Hz(benchmark::State& st) {
  auto s = base();
  s.controller.rate_hz = 200;
  runScenario(st, s);
}
BENCHMARK(Sosmc200Hz)->Unit(benchmark::kMillisecond);

static void Sosmc50Hz(benchmark::State& st) {
  auto s = base();
  s.controller.rate_hz = 50;
  runScenario(st, s);
}
BENCHMARK(Sosmc50Hz)->Unit(benchmark::kMillisecond);

static void Integrator(benchmark::State& st, biomech::IntegratorKind integrator, double accuracy) {
  auto s = base();
  s.sim.integrator = integrator;
  s.sim.accuracy = accuracy;
  runScenario(st, s);
}
BENCHMARK_CAPTURE(Integrator, rk3_1e-6, biomech::IntegratorKind::Rk3, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Integrator, fixed_rk2, biomech::IntegratorKind::FixedRk2, 1e-6)->Unit(benchmark::kMillisecond);

// Each integrator side by side against RK-Merson at 1e-8 on the same scenario:
// speed, realizations per simulated ms, and the largest knee deviation over the
// run (knee_dev_deg) with the default 12-bit knee sensor and with an ideal one
// (knee_dev_ideal_deg: without the ADC's steps the closed loop is continuous, so
// this is the integration error alone; see tests/test_fast_integrator.cpp).
// VsReferenceWalk does the same for the default walk. The table printed at the
// end names the Simbody library (biomech/simbody_build.h); with MRKNEE_BENCH_ROWS
// set, its rows are appended to that file as TSV, and bench/side_by_side.sh
// puts the rows of two builds (two libraries) in one table.
namespace {
double maxKneeDeviation(const biomech::RunResult& a, const biomech::RunResult& b) {
  double d = 0;
  for (size_t i = 0; i < std::min(a.rows.size(), b.rows.size()); ++i)
    d = std::max(d, std::abs(a.rows[i].knee_deg - b.rows[i].knee_deg));
  return a.rows.size() == b.rows.size() ? d : INFINITY;
}
biomech::Scenario referenceOf(biomech::Scenario s) {
  s.sim.integrator = biomech::IntegratorKind::RkMerson;
  s.sim.accuracy = 1e-8;
  return s;
}
const biomech::RunResult& reference(const biomech::Scenario& s) {
  static std::map<std::pair<biomech::Mode, int>, biomech::RunResult> cache;  // by mode and ADC bits
  const auto key = std::make_pair(s.mode, s.sensor.adc_bits);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  return cache.emplace(key, biomech::run(referenceOf(s))).first->second;
}
// The metrics' distance from the reference's noise floor (biomech/noise_floor.h):
// z of the worst metric; the accuracy contract of the 12-bit default is z <= 3.
// The same ensemble for both (15 RK-Merson references: accuracies 1e-6 to 1e-10
// and microdegree starts). A walk's starts alone do not spread its metrics (9
// starts at 1e-8 agree to 1e-3 in every one), its accuracies do.
const biomech::MetricNoiseFloor& noiseFloor(const biomech::Scenario& s) {
  static std::map<biomech::Mode, biomech::MetricNoiseFloor> floors;
  auto it = floors.find(s.mode);
  if (it != floors.end()) return it->second;
  biomech::Scenario f = s.mode == biomech::Mode::Bench ? base() : s;
  f.sensor = biomech::Scenario{}.sensor;
  f.load_sensor = biomech::Scenario{}.load_sensor;
  return floors.emplace(s.mode, biomech::metricNoiseFloor(f)).first->second;
}
struct SideBySide {
  std::string name;
  double rtf_cpu, rtf_wall, realizations_per_ms, knee_dev, knee_dev_ideal, z;
  std::string z_metric;
};
std::vector<SideBySide> g_rows;  // printed together after the run

void sideBySide(benchmark::State& st, biomech::Scenario s, const std::string& label) {
  const biomech::RunResult r = runScenario(st, s);
  const biomech::MetricZ z = biomech::worstMetricZ(noiseFloor(s), r.metrics);
  st.counters["knee_dev_deg"] = maxKneeDeviation(reference(s), r);
  st.counters["metric_z"] = z.z;
  s.sensor.adc_bits = 0;
  s.load_sensor.adc_bits = 0;
  st.counters["knee_dev_ideal_deg"] = maxKneeDeviation(reference(s), biomech::run(s));
  const SideBySide row{label, st.counters["realtime_factor_cpu"], st.counters["realtime_factor"],
                       st.counters["realizations_per_sim_ms"], st.counters["knee_dev_deg"],
                       st.counters["knee_dev_ideal_deg"], z.z, z.name};
  // The harness calls a benchmark more than once while it sizes the iterations: the last call counts.
  auto it = std::find_if(g_rows.begin(), g_rows.end(), [&](const SideBySide& x) { return x.name == row.name; });
  if (it != g_rows.end()) *it = row;
  else g_rows.push_back(row);
}
}  // namespace
static void VsReference(benchmark::State& st, biomech::IntegratorKind integrator, double accuracy) {
  auto s = base();
  s.sim.integrator = integrator;
  s.sim.accuracy = accuracy;
  const std::string name = biomech::integratorName(integrator);
  const std::string label = "bench 3 s, " + name + (biomech::fixedSchemeOf(integrator) ? "" : " 1e-6");
  sideBySide(st, s, label);
}
BENCHMARK_CAPTURE(VsReference, rk_merson_1e-6, biomech::IntegratorKind::RkMerson, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VsReference, rk3_1e-6, biomech::IntegratorKind::Rk3, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VsReference, fixed_euler, biomech::IntegratorKind::FixedEuler, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VsReference, fixed_rk2, biomech::IntegratorKind::FixedRk2, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VsReference, fixed_rk3, biomech::IntegratorKind::FixedRk3, 1e-6)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VsReference, fixed_rk4, biomech::IntegratorKind::FixedRk4, 1e-6)->Unit(benchmark::kMillisecond);
// The default walk (12 strides, RK-Merson 1e-6), against RK-Merson at 1e-8.
static void VsReferenceWalk(benchmark::State& st) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  sideBySide(st, s, "walk 12 strides, rk-merson 1e-6");
}
BENCHMARK(VsReferenceWalk)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(Integrator, verlet_1e-3, biomech::IntegratorKind::Verlet, 1e-3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Integrator, rk_merson_1e-3, biomech::IntegratorKind::RkMerson, 1e-3)->Unit(benchmark::kMillisecond);

// Whole-cycle walking at its defaults (12 strides of Camargo normal, 13.4 s):
// issue 12's target is 10x real time on one core.
static void WalkingLevel(benchmark::State& st) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  runScenario(st, s);
}
BENCHMARK(WalkingLevel)->Unit(benchmark::kMillisecond)->Iterations(3);

// One full realization of the model after the state changed: the unit of cost
// of every integrator stage.
static void OneRealization(benchmark::State& st) {
  const biomech::KneeModel model(base());
  SimTK::State s = model.initialState();
  double t = 0;
  for (auto _ : st) {
    t += 1e-6;
    s.setTime(t);  // invalidates Time and above, as an integrator stage does
    model.system().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getUDot()[0]);
  }
}
BENCHMARK(OneRealization)->Unit(benchmark::kMicrosecond);

// One stage of the fixed-step path: new time and state, the prescribed hip,
// the realization and the rates read back. Measured 7.2-7.6 us against
// OneRealization's 5.5: a new q (the step's, or the prescribed hip's) costs
// Simbody about 1.9 us more than a new time alone, so two stages a millisecond
// cost about 15 us, a ceiling near 67x real time before any controller work.
static void OneFixedStepStage(benchmark::State& st) {
  const biomech::KneeModel model(base());
  SimTK::State s = model.initialState();
  const auto& sys = model.system();
  sys.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector y0 = s.getY();
  SimTK::Vector k;
  double t = 0;
  for (auto _ : st) {
    t += 1e-6;
    s.setTime(t);
    s.updY() = y0;
    sys.realize(s, SimTK::Stage::Time);
    sys.prescribeQ(s);
    sys.realize(s, SimTK::Stage::Position);
    sys.prescribeU(s);
    sys.realize(s, SimTK::Stage::Acceleration);
    k = s.getYDot();
    benchmark::DoNotOptimize(k[0]);
  }
}
BENCHMARK(OneFixedStepStage)->Unit(benchmark::kMicrosecond);

// The same for the walking model (body, socket, sound leg, contact, work ledger).
static void OneWalkingRealization(benchmark::State& st) {
  biomech::Scenario sc;
  sc.mode = biomech::Mode::Walk;
  const biomech::KneeModel model(sc);
  SimTK::State s = model.initialState(0.3 * model.scenario().gait.cycle_s);
  double t = s.getTime();
  for (auto _ : st) {
    t += 1e-6;
    s.setTime(t);
    model.system().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getUDot()[0]);
  }
}
BENCHMARK(OneWalkingRealization)->Unit(benchmark::kMicrosecond);

// The floor: Simbody alone on the same two-pin pendulum (gravity only, no Motion,
// no damper), with a 1 kHz PeriodicEventHandler that does nothing. What this
// costs is Simbody's, whatever the model adds.
namespace {
class NoOpHandler : public SimTK::PeriodicEventHandler {
 public:
  NoOpHandler() : SimTK::PeriodicEventHandler(1e-3) {}
  void handleEvent(SimTK::State&, SimTK::Real, bool&) const override {}
};
}  // namespace
static void BareSimbodyPendulum(benchmark::State& st, bool events) {
  using namespace SimTK;
  MultibodySystem sys;
  SimbodyMatterSubsystem matter(sys);
  GeneralForceSubsystem forces(sys);
  Force::Gravity(forces, matter, -YAxis, 9.81);
  const Body::Rigid body(MassProperties(1.0, Vec3(0, -0.3, 0), Inertia(0.05).shiftFromMassCenter(Vec3(0, -0.3, 0), 1.0)));
  MobilizedBody::Pin thigh(matter.Ground(), Transform(), body, Transform());
  MobilizedBody::Pin shank(thigh, Transform(Vec3(0, -0.46, 0)), body, Transform());
  if (events) sys.addEventHandler(new NoOpHandler);
  sys.realizeTopology();
  double simulated = 0, realizations = 0;
  for (auto _ : st) {
    State s = sys.getDefaultState();
    thigh.setOneQ(s, MobilizerQIndex(0), 0.5);
    RungeKuttaMersonIntegrator integ(sys);
    integ.setAccuracy(1e-6);
    if (events) integ.setMaximumStepSize(1e-3);  // as run() does at 1 kHz
    TimeStepper ts(sys, integ);
    ts.initialize(s);
    ts.stepTo(3.0);
    simulated += 3.0;
    realizations += static_cast<double>(integ.getNumRealizations());
  }
  st.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  st.counters["realizations_per_sim_ms"] = realizations / (simulated * 1e3);
}
BENCHMARK_CAPTURE(BareSimbodyPendulum, events_1kHz, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BareSimbodyPendulum, no_events, false)->Unit(benchmark::kMillisecond);

// Every integrator side by side in one table (after the benchmarks' own lines).
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  if (!g_rows.empty()) {
    std::printf("\n%s\n%-38s %9s %9s %8s %12s %12s %8s  %s\n", biomech::simbodyBuild(), "run, integrator", "x rt cpu",
                "x rt wall", "real/ms", "knee dev 12b", "knee dev id", "metric z", "(worst metric; contract z <= 3)");
    for (const SideBySide& r : g_rows)
      std::printf("%-38s %9.1f %9.1f %8.2f %12.4f %12.4f %8.2f  %s\n", r.name.c_str(), r.rtf_cpu, r.rtf_wall,
                  r.realizations_per_ms, r.knee_dev, r.knee_dev_ideal, r.z, r.z_metric.c_str());
    std::printf("knee dev: largest |knee - knee of RK-Merson 1e-8| over the run (deg), 12-bit and ideal sensor\n");
    if (const char* path = std::getenv("MRKNEE_BENCH_ROWS")) {
      if (FILE* f = std::fopen(path, "a")) {
        for (const SideBySide& r : g_rows)
          std::fprintf(f, "%s\t%s\t%.1f\t%.1f\t%.2f\t%.4f\t%.4f\t%.2f\t%s\n", r.name.c_str(), biomech::simbodyBuild(),
                       r.rtf_cpu, r.rtf_wall, r.realizations_per_ms, r.knee_dev, r.knee_dev_ideal, r.z, r.z_metric.c_str());
        std::fclose(f);
      }
    }
  }
  benchmark::Shutdown();
  return 0;
}
