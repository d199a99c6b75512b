// The bound explains itself (issue 25, items 11 to 13): what `mrknee bound`
// says when no start converged, a bound directory that reruns the bound and
// records its weights, and the bound's saturated fraction on a bang-bang schedule.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "biomech/run.h"
#include "biomech/scenario.h"
#include "bound/bound.h"
#include "controllers/laws.h"
#include "io/plot.h"
#include "io/scenario_yaml.h"
#include "program_run.h"

namespace b = mrknee::biomech;
namespace bd = mrknee::bound;
namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;

namespace {

fs::path tempDir(const std::string& what) {
  const fs::path p = mrknee::testing::scratchPath(what);
  fs::remove_all(p);
  return p;
}

// One cycle of the bench, one start: a bound in a few seconds.
const std::string kShort = "--set sim.cycles=1 --set bound.periodic=false --set bound.starts=1 ";

// Two iterations cannot meet IPOPT's convergence test on a thousand commands:
// the bound must not call that a local optimum, and must say how to go further.
TEST(BoundReport, AnIterationLimitIsNotALocalOptimum) {
  const fs::path out = tempDir("bound-notconverged");
  const auto r = runProgram("bound " + kShort + "--set bound.max_iterations=2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("NOT CONVERGED (iteration limit)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--set bound.max_iterations=8"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("a local optimum (best"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(slurp(out / "bound.json"));
  EXPECT_FALSE(j["converged"].get<bool>());
  const std::string st = j["statement"].get<std::string>();
  EXPECT_EQ(st.rfind("Not converged (iteration limit)", 0), 0u) << st;
  EXPECT_NE(st.find("bound.max_iterations"), std::string::npos) << st;
  fs::remove_all(out);
}

// With Imax near 0 the problem is flat and IPOPT converges at once: then, and
// only then, the bound is called a local optimum.
TEST(BoundReport, AConvergedBoundIsALocalOptimum) {
  const fs::path out = tempDir("bound-converged");
  const auto r = runProgram("bound " + kShort + "--set damper.i_max_a=1e-6 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("a local optimum (best of the starts)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("NOT CONVERGED"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(slurp(out / "bound.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["statement"].get<std::string>().rfind("A local optimum", 0), 0u);
  fs::remove_all(out);
}

// The bound directory's scenario.yaml reruns the bound: `mrknee bound` of it
// writes the same bound.json, byte for byte (the wall times are in run.json),
// and bound.json records the weights it used.
TEST(BoundReport, ItsScenarioFileRerunsTheSameBound) {
  const fs::path a = tempDir("bound-rerun-a"), rerun = tempDir("bound-rerun-b");
  const auto r = runProgram("bound --quiet " + kShort +
                            "--set bound.max_iterations=15 --set bound.stance_weight=0.25 "
                            "--set bound.current_change_weight=0.003 --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string yaml = slurp(a / "scenario.yaml");
  EXPECT_EQ(yaml.rfind("# ", 0), 0u) << yaml.substr(0, 200);
  EXPECT_NE(yaml.substr(0, yaml.find("mrknee_version")).find("mrknee bound scenario.yaml"), std::string::npos)
      << yaml.substr(0, 300);
  const std::string first = slurp(a / "bound.json");
  const auto j = nlohmann::json::parse(first);
  EXPECT_EQ(j["weights"]["stance"].get<double>(), 0.25);
  EXPECT_EQ(j["weights"]["command_change"].get<double>(), 0.003);
  EXPECT_EQ(j["settings"]["stance_weight"].get<double>(), 0.25);
  EXPECT_EQ(j["settings"]["max_iterations"].get<long long>(), 15);
  EXPECT_TRUE(nlohmann::json::parse(slurp(a / "run.json")).contains("bound_seconds"));

  const auto again = runProgram("bound --quiet " + (a / "scenario.yaml").string() + " --out " + rerun.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(slurp(rerun / "bound.json"), first);
  EXPECT_EQ(slurp(rerun / "metrics.json"), slurp(a / "metrics.json"));
  EXPECT_EQ(slurp(rerun / "timeseries.csv"), slurp(a / "timeseries.csv"));
  fs::remove_all(a);
  fs::remove_all(rerun);
}

b::Scenario oneCycle() {
  b::Scenario s;
  s.sim.cycles = 1;
  s.sim.eval_cycles = 1;
  b::validate(s);
  return b::resolveDefaults(s);
}

// The replay of a schedule through Simbody, its saturated samples marked.
b::RunResult replayed(const b::Scenario& s, const std::vector<double>& schedule) {
  const mrknee::controllers::ScheduleLaw law(schedule, 1.0 / s.controller.rate_hz, false);
  b::RunResult r = b::run(s, &law);
  bd::markSaturatedSamples(s, r, 0.0, s.damper.i_max_a);
  return r;
}

// A bang-bang schedule is saturated at every sample, though an interior-point
// optimum is never exactly on its bounds: its commands here sit 1e-7 A inside
// them, as IPOPT leaves them (bound_relax_factor 1e-8, the barrier's push).
TEST(BoundReport, ABangBangScheduleIsSaturated) {
  const b::Scenario s = oneCycle();
  const double imax = s.damper.i_max_a;
  const int n = static_cast<int>(s.sim.cycles * s.gait.cycle_s * s.controller.rate_hz) + 1;
  std::vector<double> bang(n), half(n), mixed(n);
  for (int k = 0; k < n; ++k) {
    bang[k] = (k / 100) % 2 ? imax - 1e-7 : 1e-7;  // 100 ms at each limit in turn
    half[k] = 0.5 * imax;
    mixed[k] = k % 2 ? bang[k] : 0.5 * imax;
  }
  const b::RunResult on = replayed(s, bang), off = replayed(s, half), both = replayed(s, mixed);
  ASSERT_TRUE(on.complete && off.complete && both.complete) << on.failure << off.failure << both.failure;
  EXPECT_DOUBLE_EQ(on.metrics.saturated_fraction, 1.0);
  EXPECT_DOUBLE_EQ(off.metrics.saturated_fraction, 0.0);
  // Every other sample: half of them, one sample's share either way.
  EXPECT_NEAR(both.metrics.saturated_fraction, 0.5, 1.0 / n);
  // The tolerance is 1e-3 of the range: 2 mA at Imax 2 A is in, 3 mA is not.
  EXPECT_TRUE(bd::atLimit(2e-3 * 0.999, 0.0, 2.0));
  EXPECT_FALSE(bd::atLimit(3e-3, 0.0, 2.0));
  EXPECT_TRUE(bd::atLimit(2.0 - 1.9e-3, 0.0, 2.0));
  // An unconstrained torque (IPOPT's 1e19 for none) is never at a limit.
  EXPECT_FALSE(bd::atLimit(5.0, -1e19, 1e19));
}

// The swing-alone bound of the bench is almost bang-bang (README, "The passivity
// bound": 81 % of its evaluated samples within 2 mA of 0 A or Imax): its
// saturated_fraction says so (0.0 before issue 25).
TEST(BoundReport, TheSwingBoundIsMostlySaturated) {
  const fs::path out = tempDir("bound-saturated");
  const auto r = runProgram("bound --quiet " + kShort + "--set bound.max_iterations=60 --set bound.stance_weight=0 --out " +
                            out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
  EXPECT_GT(m["saturated_fraction"].get<double>(), 0.5) << m.dump();
  const auto j = nlohmann::json::parse(slurp(out / "bound.json"));
  EXPECT_EQ(j["bound"]["metrics"]["saturated_fraction"].get<double>(), m["saturated_fraction"].get<double>());
  fs::remove_all(out);
}

// The bound's pictures show the controllers beside it (plots/controllers/, one
// line per controller and the bound), and the current's figure says what the
// unshaded cycle before the evaluated one is.
TEST(BoundReport, ItsPlotsShowTheControllersBesideIt) {
  if (!mrknee::io::gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path out = tempDir("bound-plots");
  const std::string saved = std::getenv("MRKNEE_NO_PLOTS") ? std::getenv("MRKNEE_NO_PLOTS") : "";
  ::unsetenv("MRKNEE_NO_PLOTS");
  const auto r = runProgram("bound --quiet --set sim.cycles=2 --set bound.starts=1 --set bound.max_iterations=5 --out " +
                            out.string());
  if (!saved.empty()) ::setenv("MRKNEE_NO_PLOTS", saved.c_str(), 1);
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"knee_angle.png", "knee_error.svg", "command.png", "command.svg"})
    EXPECT_TRUE(fs::exists(out / "plots" / "controllers" / f)) << f;
  // The command figure: the bound's current beside the scenario's own controller's (sosmc).
  const std::string command = slurp(out / "plots" / "controllers" / "command.gp");
  EXPECT_NE(command.find("\"bound\""), std::string::npos) << command;
  EXPECT_NE(command.find("sosmc"), std::string::npos) << command;
  const std::string gp = slurp(out / "plots" / "controllers" / "compare_plots.gp");
  for (const char* name : {"\"bound\"", "\"sosmc\"", "\"smc\"", "\"constant\""})
    EXPECT_NE(gp.find(std::string("title ") + name), std::string::npos) << name;
  const std::string run_gp = slurp(out / "plots" / "run_plots.gp");
  EXPECT_NE(run_gp.find("before, the run settles (not evaluated)"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
