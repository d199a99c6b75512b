// Issue 25, items 7 to 10: no silent no-ops, errors in the user's words, sweep
// files refused before they run, every argument checked before any work. Each
// test failed on main before the change it covers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/errors.h"
#include "biomech/scenario.h"
#include "io/scenario_yaml.h"
#include "program_run.h"
#include "studies/sweeps/spec.h"

namespace fs = std::filesystem;
using mrknee::InputError;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;
using namespace mrknee;

namespace {
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(mrknee::testing::scratchPath("inputs-" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The InputError a sweep text gives ("" when it parses).
std::string sweepError(const std::string& text, const sweeps::SweepLimits& limits = {}) {
  try {
    sweeps::parseSweep(text, "s.yaml", "", limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

biomech::Scenario scenarioWith(const std::vector<std::string>& sets) {
  biomech::Scenario s;
  for (const auto& set : sets) io::applySet(s, set);
  return s;
}
}  // namespace

// ---- 9. Sweep files refused ------------------------------------------------------

// The worst of the issue: a key twice in a grid gave results.csv two columns for
// one value, every metric column shifted by one.
TEST(SweepFileChecks, DuplicateGridKeyIsRefusedWithBothLines) {
  const std::string e = sweepError("grid:\n  controller.rate_hz: [500, 1000]\n  controller.rate_hz: [250]\n");
  EXPECT_TRUE(has(e, "s.yaml:3: grid: key controller.rate_hz given twice (first at line 2)")) << e;
  // The same in a random sweep's keys and in one row of a list.
  EXPECT_TRUE(has(sweepError("random: {count: 2, keys: {sim.cycles: {choice: [1]}, sim.cycles: {choice: [2]}}}\n"),
                  "given twice"));
  EXPECT_TRUE(has(sweepError("list: [{sim.cycles: 1, sim.cycles: 2}]\n"), "given twice"));
}

TEST(SweepFileChecks, DuplicateGridKeyExitsTwoAndWritesNothing) {
  TempDir d("dup");
  std::ofstream(d / "dup.yaml") << "grid:\n  controller.rate_hz: [500]\n  controller.rate_hz: [1000]\n";
  const auto r = runProgram("sweep " + (d / "dup.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "dup.yaml:3")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

TEST(SweepFileChecks, StepAndCountTogetherAreRefused) {
  const std::string e = sweepError("grid:\n  controller.rate_hz: {from: 500, to: 1000, step: 250, count: 3}\n");
  EXPECT_TRUE(has(e, "s.yaml:2: key controller.rate_hz: give step or count, not both")) << e;
  EXPECT_TRUE(has(sweepError("grid:\n  controller.rate_hz: {from: 500, to: 1000, stpe: 250, count: 3}\n"),
                  "unknown entry stpe"));
}

// sim.cycles 1, 1.5, 2, 2.5, 3 rounded into 1, 2, 2, 3, 3: repeated conditions.
TEST(SweepFileChecks, FractionalRangeOnAnIntegerKeyIsRefused) {
  const std::string e = sweepError("grid:\n  sim.cycles: {from: 1, to: 3, step: 0.5}\n");
  EXPECT_TRUE(has(e, "s.yaml:2: key sim.cycles: an integer key, and this range gives 1.5")) << e;
  EXPECT_TRUE(has(sweepError("grid:\n  sim.cycles: {from: 1, to: 2, count: 3}\n"), "an integer key"));
  EXPECT_EQ(sweepError("grid:\n  sim.cycles: {from: 1, to: 7, count: 4}\n"), "");  // 1, 3, 5, 7
}

TEST(SweepFileChecks, RandomWithoutKeysIsRefused) {
  const std::string e = sweepError("random: {seed: 1, count: 3, keys: {}}\n");
  EXPECT_TRUE(has(e, "s.yaml:1: random: keys: expected at least one key")) << e;
}

// `mrknee bound` refuses a walk up front; a sweep ran every condition and wrote
// `ok` rows with the bound's error in them.
TEST(SweepFileChecks, BoundOffTheBenchIsRefused) {
  const std::string e = sweepError("set: {mode: walk}\nbound: true\ngrid: {controller.rate_hz: [500, 1000]}\n");
  EXPECT_TRUE(has(e, "s.yaml:2: bound: true: the bound is computed on the bench")) << e;
  EXPECT_TRUE(has(e, "condition 0 has mode walk")) << e;
  // Swept into walking for one condition: that one is named.
  const std::string swept = sweepError("bound: true\nlist: [{mode: bench}, {mode: walk}]\n");
  EXPECT_TRUE(has(swept, "condition 1 has mode walk")) << swept;
  EXPECT_EQ(sweepError("bound: true\ngrid: {controller.rate_hz: [500, 1000]}\n"), "");
}

// A million conditions from one step typo: refused before they are made, and
// the message says how to allow it in the caller's words.
TEST(SweepFileChecks, LargeSweepNeedsToBeAllowed) {
  const std::string e = sweepError("grid:\n  controller.rate_hz: {from: 100, to: 1099, step: 1}\n"
                                   "  controller.fsm.extension_rate_deg_s: {from: 0, to: 999, step: 1}\n");
  EXPECT_TRUE(has(e, "grid: 1000000 conditions, more than the 100000")) << e;
  EXPECT_TRUE(has(e, "--allow-large")) << e;
  EXPECT_TRUE(has(sweepError("random: {count: 200000, keys: {sim.cycles: {choice: [1]}}}\n"), "200000 conditions"));
  // The threshold is the limit's, and the caller's words are its own.
  sweeps::SweepLimits ten{10, "allow_large=True"};
  const std::string eleven = sweepError("grid: {controller.rate_hz: {from: 100, to: 200, step: 10}}\n", ten);
  EXPECT_TRUE(has(eleven, "11 conditions, more than the 10")) << eleven;
  EXPECT_TRUE(has(eleven, "allow_large=True")) << eleven;
  EXPECT_EQ(sweepError("grid: {controller.rate_hz: {from: 100, to: 200, step: 10}}\n"), "");
}

// ---- 7. Keys with no effect --------------------------------------------------------

// A speed with a measured gait gave seven identical rows.
TEST(NoEffectKeys, SweepOfTheSpeedOfAMeasuredGaitIsRefused) {
  const std::string e = sweepError("grid:\n  gait.speed_mps: {from: 0.9, to: 1.5, step: 0.1}\n");
  EXPECT_TRUE(has(e, "s.yaml:2: key gait.speed_mps:")) << e;
  EXPECT_TRUE(has(e, "has no effect with gait.source camargo2021-normal")) << e;
  // With the library gait it is the sweep it was meant to be; and a sweep that
  // also sweeps the source runs, its measured-gait rows invalid (they say why).
  EXPECT_EQ(sweepError("set: {gait.source: library}\ngrid:\n  gait.speed_mps: [0.9, 1.5]\n"), "");
  EXPECT_EQ(sweepError("grid:\n  gait.source: [library, camargo2021-normal]\n  gait.speed_mps: [0.9, 1.5]\n"), "");
}

TEST(NoEffectKeys, SimulateRefusesASpeedTheGaitCannotTake) {
  TempDir d("speed");
  const auto r = runProgram("simulate --quiet --set gait.speed_mps=1.5 --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "key gait.speed_mps: 1.5 m/s has no effect")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// gait.incline_deg 25 in walk mode, overridden by gait.follow_terrain: exit 0 and
// scenario.yaml recorded 25.
TEST(NoEffectKeys, AnInclineTheTerrainOverridesIsWarnedAndNotRecorded) {
  const auto m = biomech::describe(scenarioWith({"mode=walk", "gait.source=library", "gait.incline_deg=25"}));
  EXPECT_TRUE(has(m->warning, "key gait.incline_deg: 25 deg is not used: gait.follow_terrain")) << m->warning;
  EXPECT_EQ(m->scenario.gait.incline_deg, 0.0);  // level ground: what was walked
  EXPECT_TRUE(has(io::scenarioToYaml(m->scenario), "incline_deg: 0 ")) << io::scenarioToYaml(m->scenario);
  // On a ramp the terrain's incline is recorded; the default 0 is not a value the user set: no warning.
  const auto ramp = biomech::describe(scenarioWith({"mode=walk", "gait.source=library", "terrain.type=ramp",
                                                   "terrain.incline_deg=5"}));
  EXPECT_FALSE(has(ramp->warning, "gait.incline_deg")) << ramp->warning;
  EXPECT_NEAR(ramp->scenario.gait.incline_deg, 5.0, 1e-12);  // through the key's rad conversion and back
}

TEST(NoEffectKeys, ARampWithAMeasuredLevelGaitIsWarned) {
  const auto m = biomech::describe(scenarioWith({"mode=walk", "terrain.type=ramp", "terrain.incline_deg=5"}));
  EXPECT_TRUE(has(m->warning, "key gait.source: camargo2021-normal is measured at 0 deg and does not follow the 5 deg ramp"))
      << m->warning;
  // A measured gait of the ramp's own incline follows it.
  const auto embry = biomech::describe(scenarioWith({"mode=walk", "terrain.type=ramp", "terrain.incline_deg=5",
                                                    "gait.source=embry2018-p5deg-sl1p33"}));
  EXPECT_FALSE(has(embry->warning, "does not follow")) << embry->warning;
}

TEST(NoEffectKeys, GaitShowRefusesASpeedAndInclineOfAMeasuredGait) {
  const auto r = runProgram("gait show camargo2021-normal --speed 1.7 --incline 8");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "only the gait library is interpolated at a speed and incline")) << r.output;
  EXPECT_EQ(runProgram("gait show library --speed 1.7 --incline 8").status, 0);
}

// ---- 8. Errors in the user's words --------------------------------------------------

TEST(UserWords, LibraryRangeNamesTheKeySetAndNoFunction) {
  TempDir d("range");
  const auto r = runProgram("simulate --quiet --set gait.source=library --set gait.speed_mps=3 --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "key gait.speed_mps: 3 m/s is outside the data range")) << r.output;
  EXPECT_TRUE(has(r.output, "set gait.extrapolate: true")) << r.output;
  EXPECT_FALSE(has(r.output, "gaitFor")) << r.output;
  EXPECT_FALSE(has(r.output, "gait.source:")) << r.output;
  // The ramp's incline is the key when the library gait follows the terrain.
  const auto ramp = runProgram("simulate --quiet --set mode=walk --set gait.source=library --set terrain.type=ramp "
                               "--set terrain.incline_deg=15 --out " + (d / "out"));
  EXPECT_EQ(ramp.status, 2) << ramp.output;
  EXPECT_TRUE(has(ramp.output, "key terrain.incline_deg: 15 deg is outside the data range")) << ramp.output;
  // gait show speaks of its own options.
  const auto show = runProgram("gait show library --speed 3");
  EXPECT_EQ(show.status, 2) << show.output;
  EXPECT_TRUE(has(show.output, "speed 3 m/s is outside the data range")) << show.output;
  EXPECT_FALSE(has(show.output, "gaitFor")) << show.output;
}

TEST(UserWords, ControllersOptionIsNamedNotTheKeyItSets) {
  const auto r = runProgram("compare --quiet --controllers fsm,foo");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--controllers: no controller foo")) << r.output;
  EXPECT_FALSE(has(r.output, "--set")) << r.output;
}

TEST(UserWords, AnEmptyValueIsCalledEmpty) {
  const auto r = runProgram("simulate --quiet --set walk.body_mass_kg=");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--set: key walk.body_mass_kg: expected a number, found an empty value")) << r.output;
  EXPECT_FALSE(has(r.output, "section")) << r.output;
  EXPECT_FALSE(has(r.output, "--set:1:")) << r.output;
}

// A whole number written as 2.0 (or a float from Python and JSON) for an integer key.
TEST(UserWords, AWholeFloatIsAnIntegerKeysValue) {
  biomech::Scenario s;
  io::applySet(s, "sim.cycles=2.0");
  EXPECT_EQ(s.sim.cycles, 2);
  try {
    io::applySet(s, "sim.cycles=2.5");
    ADD_FAILURE() << "2.5 taken for an integer key";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "key sim.cycles: expected an integer")) << e.what();
  }
}

// ---- 10. Every argument checked before running -------------------------------------

TEST(ArgumentsFirst, CompareRefusesAControllerTwiceBeforeRunning) {
  TempDir d("twice");
  const auto r = runProgram("compare --quiet --controllers fsm,fsm --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--controllers: fsm given twice")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

TEST(ArgumentsFirst, GeometryRefusesAnExistingOutWithoutForce) {
  TempDir d("geometry");
  const auto refused = runProgram("geometry --quiet --out " + d.path.string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_TRUE(has(refused.output, "exists; nothing was overwritten (use --force")) << refused.output;
  EXPECT_FALSE(fs::exists(d.path / "geometry.csv"));
  const auto forced = runProgram("geometry --quiet --force --out " + d.path.string());
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_TRUE(fs::exists(d.path / "geometry.csv"));
}

// The example sweep files pass every check above (none of them is a no-op, a
// repeat or too large), so the checks refuse mistakes, not the documented uses.
TEST(SweepFileChecks, EveryExampleSweepStillParses) {
  size_t files = 0;
  for (const auto& f : fs::directory_iterator(fs::path(MRKNEE_SOURCE_DIR) / "examples/sweeps")) {
    if (f.path().extension() != ".yaml") continue;
    ++files;
    try {
      EXPECT_GT(sweeps::loadSweep(f.path().string()).conditions.size(), 0u) << f.path();
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  EXPECT_GE(files, 8u);
}
