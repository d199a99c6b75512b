// What an outside controller costs per sample (issue 26): the example C plugin
// (examples/plugin/sosmc.c) through the loader and the adapter against the
// built-in SosmcLaw it copies, both with the exact inverse; and the bench's
// real-time factor with each. bench/bench_controllers.py does the same for a
// Python function.
// Run: build/bench/mrknee_bench_controllers
#include <benchmark/benchmark.h>

#include <ctime>

#include "biomech/controller_registry.h"
#include "biomech/knee_model.h"
#include "biomech/run.h"

using namespace mrknee;

namespace {
biomech::Scenario scenario(const std::string& type) {
  biomech::Scenario s;  // the bench, 3 cycles at 1 kHz
  s.controller.type = type;
  s.controller.plugin_path = MRKNEE_SOSMC_PLUGIN;
  return s;
}

// One sample's law call on a swing-like measurement, moved a little each call
// so that nothing is hoisted out of the loop.
void perCall(benchmark::State& st, const std::string& type) {
  const auto law = biomech::makeControlLaw(scenario(type), controllers::InverseModel{});
  controllers::Measurement m;
  m.dt_s = 1e-3, m.thigh_rad = 0.2, m.thigh_d = 1.0, m.knee_rad = 0.6, m.knee_d = 3.0, m.shank_ref_rad = -0.3;
  controllers::LawMemory mem;
  for (auto _ : st) {
    m.t_s += 1e-3;
    m.knee_d = -m.knee_d;
    benchmark::DoNotOptimize(law->compute(m, mem));
  }
}

void realTime(benchmark::State& st, const std::string& type) {
  double simulated = 0, cpu = 0;
  for (auto _ : st) {
    const double c0 = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;  // process CPU: the load of other jobs left out
    const biomech::RunResult r = biomech::run(scenario(type));
    cpu += static_cast<double>(std::clock()) / CLOCKS_PER_SEC - c0;
    simulated += r.simulated_s;
  }
  st.counters["realtime_factor_cpu"] = simulated / cpu;
}
}  // namespace

BENCHMARK_CAPTURE(perCall, sosmc, std::string("sosmc"));
BENCHMARK_CAPTURE(perCall, plugin_sosmc, std::string("plugin"));
BENCHMARK_CAPTURE(realTime, sosmc, std::string("sosmc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(realTime, plugin_sosmc, std::string("plugin"))->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
