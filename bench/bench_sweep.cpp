// Sweep throughput (conditions per second) at 1 and 2 jobs, and their ratio:
// the conditions share nothing, so 2 jobs should give close to 2x (target >= 1.8x).
// Run: build/bench/mrknee_bench_sweep
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "studies/sweeps/engine.h"

using namespace mrknee::sweeps;

namespace {
std::map<int, double> g_rate;  // jobs -> conditions per second

// Eight short conditions (one gait cycle each), about equal in cost.
const char* const kSweep =
    "set: {sim.cycles: 1, sim.eval_cycles: 1}\n"
    "grid:\n"
    "  controller.type: [sosmc, pd]\n"
    "  nominal.shank_mass_factor: [0.9, 1.0, 1.1, 1.2]\n";

void SweepThroughput(benchmark::State& st) {
  const int jobs = static_cast<int>(st.range(0));
  const SweepSpec spec = parseSweep(kSweep, "bench", "");
  SweepRunOptions o;
  o.out_dir = (std::filesystem::temp_directory_path() / ("mrknee_bench_sweep_" + std::to_string(::getpid()))).string();
  o.jobs = jobs, o.plots = false;
  double conditions = 0, seconds = 0;
  for (auto _ : st) {
    const SweepSummary s = runSweep(spec, o);
    conditions += static_cast<double>(s.ran);
    seconds += s.wall_s;
  }
  std::filesystem::remove_all(o.out_dir);
  st.counters["conditions_per_s"] = conditions / seconds;
  g_rate[jobs] = conditions / seconds;
}
}  // namespace

BENCHMARK(SweepThroughput)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  if (g_rate.count(1) && g_rate.count(2))
    std::printf("conditions/s: 1 job %.2f, 2 jobs %.2f, ratio %.2fx (target >= 1.8x)\n", g_rate[1], g_rate[2],
                g_rate[2] / g_rate[1]);
  benchmark::Shutdown();
  return 0;
}
