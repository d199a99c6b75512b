// The passivity bound (bound/): its plant against the Simbody plant, its
// gradients against finite differences, and the sanity limits of issue 16
// (no shipped controller beats it; Imax near 0 gives the passive run; an ideal
// torque actuator tracks almost exactly; a larger Imax never raises it).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include <unistd.h>

#include "base/units.h"
#include "biomech/run.h"
#include "biomech/scenario.h"
#include "biomech/scenario_keys.h"
#include "bound/bound.h"
#include "bound/plant.h"
#include "bound/shooting.h"
#include "io/scenario_yaml.h"
#include "program_run.h"

namespace b = mrknee::biomech;
namespace bd = mrknee::bound;
namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;

namespace {

// One cycle of the bench (1000 samples at 1 kHz): the bound's tests stay short.
b::Scenario shortBench(const std::vector<std::string>& sets = {}) {
  b::Scenario s;
  s.sim.cycles = 1;
  s.sim.eval_cycles = 1;
  s.bound.starts = 2;
  s.bound.max_iterations = 60;
  // One cycle from the reference state is a transient, as the controllers' are:
  // the structural comparisons below need the same terms for both (the periodic
  // orbit has its own test).
  s.bound.periodic = false;
  for (const auto& set : sets) mrknee::io::applySet(s, set);
  b::validate(s);
  return b::resolveDefaults(s);
}

// A schedule held for 20 ms pieces, uniform in [lo, hi].
std::vector<double> randomSchedule(int n, double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> c(n);
  for (int k = 0; k < n; ++k) c[k] = k % 20 == 0 ? u(rng) : c[k - 1];
  return c;
}

struct PlantCase {
  const char* name;
  std::vector<std::string> sets;
  double lo, hi;  // the random schedule's range (A, or N m for the ideal actuator)
};

class BoundPlant : public ::testing::TestWithParam<PlantCase> {};

// The optimiser's plant is the simulator's: a random open-loop schedule gives
// the same knee through bound::Plant (RK4, 2 steps per sample) and through the
// Simbody model (RK-Merson at the scenario's 1e-6), within the 0.05 deg.
TEST_P(BoundPlant, MatchesTheSimbodyPlantUnderARandomSchedule) {
  const PlantCase& pc = GetParam();
  const b::Scenario s = shortBench(pc.sets);
  const bd::Plant plant(s, s.bound.substeps);
  const std::vector<double> c = randomSchedule(plant.samples(), pc.lo, pc.hi, 11);
  const bd::ShootingProblem problem(plant, std::vector<double>(plant.samples(), 0.0), 0.0, plant.samples());
  const std::vector<bd::State3> x = problem.rollout(c);
  const mrknee::controllers::ScheduleLaw law(c, plant.dt(), plant.idealTorque());
  const b::RunResult r = b::run(s, &law);
  ASSERT_TRUE(r.complete) << r.failure;
  ASSERT_EQ(static_cast<int>(r.rows.size()), plant.samples());
  double worst = 0, range = 0;
  for (int k = 0; k < plant.samples(); ++k) {
    worst = std::max(worst, std::abs(r.rows[k].knee_deg - mrknee::kDegPerRad * plant.kneeRad(x[k], k)));
    range = std::max(range, std::abs(r.rows[k].knee_deg - r.rows[0].knee_deg));
    EXPECT_NEAR(r.rows[k].knee_ref_deg, mrknee::kDegPerRad * plant.kneeRefRad(k), 1e-9);
  }
  EXPECT_LT(worst, 0.05) << pc.name;
  EXPECT_GT(range, 10.0) << "the schedule should move the knee";
  std::cout << pc.name << ": largest knee difference " << worst << " deg\n";
}

INSTANTIATE_TEST_SUITE_P(
    Laws, BoundPlant,
    ::testing::Values(PlantCase{"sigmoid", {}, 0.0, 2.0}, PlantCase{"bingham", {"damper.model=bingham"}, 0.0, 2.0},
                      PlantCase{"ideal_torque", {"controller.actuator=ideal-torque"}, -3.0, 3.0},
                      PlantCase{"disturbed_scaled", {"disturbance.type=sine", "disturbance.amplitude_nm=2",
                                                     "damper.force_scale=2", "damper.tau_s=0.03"}, 0.0, 2.0},
                      PlantCase{"locked_hip", {"hip.motion=locked", "hip.locked_angle_deg=20"}, 0.0, 2.0}),
    [](const ::testing::TestParamInfo<PlantCase>& i) { return std::string(i.param.name); });

// Exact derivatives: the objective's gradient and the defects' Jacobian against
// central differences at random schedules and off-trajectory segment states.
// The differences' own error is truncation h^2 f'''/6 plus rounding eps |f| / h;
// measured here it falls with h (h = 1e-7: up to 5e-3 of the gradient's scale,
// 1e-5: 2e-5, 1e-4: 2.5e-6), so rounding dominates, and h = 1e-4
// (checkGradient's default) with a tolerance of 1e-4 leaves room only for a real error.
TEST(BoundGradient, AgreesWithFiniteDifferencesAtRandomSchedules) {
  for (const char* law : {"damper.model=sigmoid", "damper.model=bingham", "controller.actuator=ideal-torque"}) {
    const b::Scenario s = shortBench({law, "bound.stance_weight=0.3"});
    const bd::Plant plant(s, s.bound.substeps);
    std::vector<double> pct(plant.samples());
    for (int k = 0; k < plant.samples(); ++k) pct[k] = plant.gaitPercent(k);
    std::vector<double> w = bd::sampleWeights(s, pct);
    for (double& x : w) x *= mrknee::kDegPerRad * mrknee::kDegPerRad;
    for (const auto& [seg, periodic] : {std::pair{50, -1}, std::pair{plant.samples(), -1}, std::pair{50, 300}}) {
      const bd::ShootingProblem p(plant, w, 1e-3, seg, periodic);
      const bool torque = plant.idealTorque();
      std::vector<double> v = p.variablesOf(randomSchedule(plant.samples(), torque ? -2.0 : 0.0, 2.0, 3));
      // Segment states off the rollout, so that the defects are not zero.
      std::mt19937 rng(5);
      std::normal_distribution<double> n(0.0, 0.02);
      for (int i = p.controls(); i < p.variables(); ++i) v[i] += n(rng);
      const bd::GradientCheck g = bd::checkGradient(p, v, 40, 17);
      EXPECT_EQ(g.components, 40);
      EXPECT_LT(g.max_rel_error, 1e-4) << law << ", segment " << seg << " samples, periodic from " << periodic;
    }
  }
}

// One bound of the short bench, shared by the tests that read it.
const bd::BoundResult& shortBound() {
  static const bd::BoundResult r = bd::computeBound(shortBench());
  return r;
}

TEST(Bound, ReplayThroughSimbodyFollowsTheOptimiser) {
  const bd::BoundResult& r = shortBound();
  ASSERT_TRUE(r.replay.complete) << r.replay.failure;
  EXPECT_LT(r.replay_max_deviation_deg, 0.05);
  EXPECT_NEAR(r.replay_cost, r.cost, 1e-3 * r.cost);
  for (double c : r.controls) {
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, r.scenario.damper.i_max_a);
  }
  // The schedule is what the replay held.
  ASSERT_EQ(r.replay.rows.size(), r.controls.size());
  for (size_t k = 0; k < r.controls.size(); ++k) EXPECT_DOUBLE_EQ(r.replay.rows[k].current_cmd_a, r.controls[k]);
}

TEST(Bound, IsNoWorseThanAnyShippedController) {
  const bd::BoundResult& r = shortBound();
  ASSERT_EQ(r.controllers.size(), bd::shippedControllers().size());
  int compared = 0;
  for (const auto& c : r.controllers) {
    if (!std::isfinite(c.cost)) continue;
    ++compared;
    // The controllers' cost is computed from their own Simbody rows, the bound's from its replay.
    EXPECT_LE(r.replay_cost, c.cost * (1 + 1e-6)) << c.type;
  }
  EXPECT_GE(compared, 5);
  double best = INFINITY;
  for (const auto& c : r.controllers) best = std::min(best, c.cost);
  EXPECT_LE(r.replay_cost, best * (1 + 1e-6));
  // And each start was optimised, not just kept: below where it began.
  for (const auto& st : r.starts) EXPECT_LT(st.solve.cost, st.start_cost) << st.name;
}

// bound.periodic (the default): the evaluated cycle ends in the state it
// started in, and the Simbody replay still follows the optimiser.
TEST(Bound, ThePeriodicOrbitCloses) {
  const bd::BoundResult r = bd::computeBound(
      shortBench({"sim.cycles=2", "bound.periodic=true", "bound.starts=1", "bound.max_iterations=150"}));
  ASSERT_TRUE(r.replay.complete) << r.replay.failure;
  EXPECT_TRUE(r.starts.front().solve.feasible) << r.starts.front().solve.status;
  // kFeasibleGap (1e-3 rad) is 0.057 deg.
  EXPECT_LT(r.periodicity_gap_deg, 0.06);
  EXPECT_LT(r.replay_max_deviation_deg, 0.05);
  std::cout << "periodic bound of two cycles: cost " << r.cost << " deg^2 s, gap " << r.periodicity_gap_deg << " deg\n";
}

// With Imax near 0 every schedule is the passive knee: the bound is the 0 A run's cost.
TEST(Bound, WithoutCurrentIsThePassiveRun) {
  const bd::BoundResult r = bd::computeBound(shortBench({"damper.i_max_a=1e-6", "bound.starts=1"}));
  const auto passive = std::find_if(r.controllers.begin(), r.controllers.end(),
                                    [](const bd::ControllerRun& c) { return c.type == "constant"; });
  ASSERT_NE(passive, r.controllers.end());
  ASSERT_TRUE(std::isfinite(passive->cost));
  // 1e-6 A moves the sigmoid's force by 6e-5 N: nothing measurable.
  EXPECT_NEAR(r.replay_cost, passive->cost, 1e-4 * passive->cost);
  EXPECT_NEAR(r.replay.metrics.swing_rms_error_deg, passive->run.metrics.swing_rms_error_deg, 1e-3);
}

// An unconstrained torque held at 1 kHz can put the knee back on its reference
// at every sample: the bound is near zero. Tolerance: 0.05 deg RMS, a hundredth
// of the damper's bound; what remains is the regularisation of torque changes.
TEST(Bound, IdealTorqueTracksAlmostExactly) {
  const bd::BoundResult r = bd::computeBound(shortBench({"controller.actuator=ideal-torque", "bound.starts=1"}));
  ASSERT_TRUE(r.replay.complete) << r.replay.failure;
  EXPECT_LT(r.replay.metrics.rms_error_deg, 0.05);
  EXPECT_LT(r.replay_max_deviation_deg, 0.05);
}

// The feasible set grows with Imax, so the bound cannot rise: each larger Imax
// also starts from the smaller one's optimum.
TEST(Bound, RaisingImaxNeverRaisesIt) {
  std::vector<std::vector<double>> given;
  double last = INFINITY;
  for (double imax : {0.5, 1.0, 2.0}) {
    const b::Scenario s = shortBench({"damper.i_max_a=" + std::to_string(imax), "bound.starts=1"});
    const bd::BoundResult r = bd::computeBound(s, {}, given);
    for (double c : r.controls) ASSERT_LE(c, imax + 1e-12);
    EXPECT_LE(r.cost, last + 1e-9) << "Imax " << imax;
    last = r.cost;
    given = {r.controls};
  }
}

TEST(BoundCli, WritesARunDirectoryAndTheOptimisersReport) {
  const fs::path out = fs::temp_directory_path() / ("mrknee-bound-cli-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = runProgram("bound --quiet --set sim.cycles=1 --set bound.periodic=false --set bound.starts=1 "
                            "--set bound.max_iterations=20 --out " +
                            out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(out / "bound.json"));
  EXPECT_EQ(j["optimiser"]["starts"].size(), 1u);
  EXPECT_LT(j["bound"]["replay_max_deviation_deg"].get<double>(), 0.05);
  EXPECT_LT(j["optimiser"]["gradient_check"]["max_rel_error"].get<double>(), 1e-4);
  // A local optimum only when the start it took converged (issue 25, item 11).
  EXPECT_EQ(j["statement"].get<std::string>().rfind(j["converged"].get<bool>() ? "A local optimum" : "Not converged", 0), 0u)
      << j["statement"];
  for (const auto& c : j["controllers"]) {
    if (!c["cost_deg2_s"].is_null()) {
      EXPECT_LE(c["efficiency"].get<double>(), 1.0 + 1e-6) << c["controller"];
    }
  }
  // The same files and columns as a simulate run.
  const fs::path sim = fs::temp_directory_path() / ("mrknee-bound-cli-sim-" + std::to_string(::getpid()));
  fs::remove_all(sim);
  ASSERT_EQ(runProgram("simulate --quiet --set sim.cycles=1 --out " + sim.string()).status, 0);
  for (const char* f : {"timeseries.csv", "metrics.json", "run.json", "scenario.yaml"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const std::string a = slurp(out / "timeseries.csv"), bb = slurp(sim / "timeseries.csv");
  EXPECT_EQ(a.substr(0, a.find('\n')), bb.substr(0, bb.find('\n')));
  fs::remove_all(out);
  fs::remove_all(sim);
}

TEST(BoundCli, BadInputExitsTwoNamingTheKeyAndWritesNothing) {
  const fs::path out = fs::temp_directory_path() / ("mrknee-bound-bad-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::pair<const char*, const char*> cases[] = {{"--set bound.stance_weight=-1", "bound.stance_weight"},
                                                       {"--set bound.current_change_weight=-0.1", "bound.current_change_weight"},
                                                       {"--set mode=walk", "mode"},
                                                       {"--set damper.model=bouc-wen", "damper.model"},
                                                       {"--set sim.cycles=1", "bound.periodic"}};
  for (const auto& [args, key] : cases) {
    const auto r = runProgram(std::string("bound --quiet ") + args + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(key), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST(BoundCli, CompareGainsTheBoundsRowAndAnEfficiencyColumn) {
  const fs::path out = fs::temp_directory_path() / ("mrknee-bound-compare-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = runProgram("compare --quiet --bound --controllers sosmc,pd --set sim.cycles=1 --set bound.starts=1 "
                            "--set bound.periodic=false --set bound.max_iterations=20 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = slurp(out / "compare.csv");
  EXPECT_NE(csv.find(",bound_cost_deg2_s,efficiency\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nbound,ok,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out / "bound.json"));
  EXPECT_TRUE(fs::exists(out / "bound" / "timeseries.csv"));
  // Each controller's efficiency is in (0, 1].
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  int rows = 0;
  while (std::getline(lines, line)) {
    const double eff = std::stod(line.substr(line.rfind(',') + 1));
    EXPECT_GT(eff, 0.0) << line;
    EXPECT_LE(eff, 1.0 + 1e-6) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 3);
  fs::remove_all(out);
}

}  // namespace

namespace {

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// The rows of a CSV as maps from column name to text.
std::vector<std::map<std::string, std::string>> readCsv(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::istringstream f(line);
    std::string cell;
    for (size_t i = 0; i < names.size() && std::getline(f, cell, ','); ++i) row[names[i]] = cell;
    rows.push_back(row);
  }
  return rows;
}

// A sweep with `bound: true`: the bound depends on the plant, not on the
// condition's controller, so two controllers share one bound and differ in efficiency.
TEST(BoundCli, ASweepWithBoundTrueAddsTheBoundsColumns) {
  const fs::path dir = fs::temp_directory_path() / ("mrknee-bound-sweep-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  writeText(dir / "sweep.yaml", "bound: true\n"
                                "set: {sim.cycles: 1, bound.periodic: false, bound.starts: 1, bound.max_iterations: 15}\n"
                                "list:\n  - {controller.type: sosmc}\n  - {controller.type: pd}\n");
  const auto r = runProgram("sweep --quiet --no-plots --jobs 2 " + (dir / "sweep.yaml").string() + " --out " +
                            (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rows = readCsv(slurp(dir / "out" / "results.csv"));
  ASSERT_EQ(rows.size(), 2u);
  const double bound0 = std::stod(rows[0].at("bound_cost_deg2_s")), bound1 = std::stod(rows[1].at("bound_cost_deg2_s"));
  EXPECT_DOUBLE_EQ(bound0, bound1);
  for (const auto& row : rows) {
    const double own = std::stod(row.at("cost_deg2_s")), eff = std::stod(row.at("efficiency"));
    EXPECT_LE(bound0, own * (1 + 1e-6));
    EXPECT_NEAR(eff, bound0 / own, 1e-5 * eff);
    EXPECT_FALSE(row.at("bound_swing_rms_error_deg").empty());
  }
  EXPECT_NE(rows[0].at("efficiency"), rows[1].at("efficiency"));
  fs::remove_all(dir);
}

// `geometry --bound` ranks the variants by their bound, best first.
TEST(BoundCli, GeometryRanksTheVariantsByTheirBound) {
  const fs::path dir = fs::temp_directory_path() / ("mrknee-bound-geometry-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  writeText(dir / "base.yaml", "sim: {cycles: 1}\nbound: {periodic: false, starts: 1, max_iterations: 15}\n");
  writeText(dir / "variants.yaml",
            "base: base.yaml\nvariants:\n"
            "  - {name: seed, linkage.l_cb_mm: 45, linkage.l_cd_mm: 240, linkage.psi0_deg: 0}\n"
            "  - {name: psi0-15deg, linkage.l_cb_mm: 45, linkage.l_cd_mm: 240, linkage.psi0_deg: 15,\n"
            "     damper.length_min_mm: 195, damper.length_max_mm: 250, damper.ref_length_mm: 222.5}\n");
  const auto r = runProgram("geometry --bound " + (dir / "variants.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("ranked by the passivity bound"), std::string::npos) << r.output;
  const auto rows = readCsv(slurp(dir / "out" / "bound_ranking.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("rank"), "1");
  EXPECT_LE(std::stod(rows[0].at("bound_cost_deg2_s")), std::stod(rows[1].at("bound_cost_deg2_s")));
  // Each variant's bound is no worse than its best controller.
  for (const auto& row : rows) {
    EXPECT_LE(std::stod(row.at("bound_cost_deg2_s")), std::stod(row.at("best_controller_cost_deg2_s")) * (1 + 1e-6));
  }
  fs::remove_all(dir);
}

}  // namespace
