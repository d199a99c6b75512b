// mrknee sweep and merge: the file format, and results.csv that does not depend
// on scheduling, interruption or sharding. Small sweeps of one-cycle runs.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/errors.h"
#include "base/random.h"
#include "biomech/run.h"
#include "cli/sweep_command.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"
#include "program_run.h"
#include "studies/sweeps/engine.h"

namespace fs = std::filesystem;
using namespace mrknee;
using namespace mrknee::cli;
using namespace mrknee::io;
using namespace mrknee::sweeps;

namespace {
// Six one-cycle conditions: a second or so on one thread.
const char* const kGrid =
    "set: {sim.cycles: 1, sim.eval_cycles: 1}\n"
    "grid:\n"
    "  controller.type: [pd, sosmc]\n"
    "  controller.rate_hz: [500, 1000, 2000]\n";

SweepSpec spec(const std::string& yaml) { return parseSweep(yaml, "test.yaml", ""); }

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mrknee_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

using mrknee::testing::slurp;

std::string runTo(const SweepSpec& s, const fs::path& dir, int jobs, Shard shard = {}, bool resume = false,
                  size_t max_conditions = SIZE_MAX) {
  SweepRunOptions o;
  o.out_dir = dir.string();
  o.jobs = jobs, o.shard = shard, o.resume = resume, o.plots = false;
  o.max_conditions = max_conditions;
  runSweep(s, o);
  return slurp(dir / "results.csv");
}

int program(const std::string& args, std::string* output) {
  FILE* p = popen((std::string(MRKNEE_BINARY) + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output->append(buf, n);
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
}  // namespace

TEST(SweepSpec, GridIsCartesianWithTheFirstKeySlowest) {
  const SweepSpec s = spec("set: {gait.source: library}\n"
                           "grid:\n  controller.rate_hz: [500, 1000]\n  gait.speed_mps: {from: 1.0, to: 1.2, count: 3}\n");
  ASSERT_EQ(s.conditions.size(), 6u);
  EXPECT_EQ(s.keys, (std::vector<std::string>{"controller.rate_hz", "gait.speed_mps"}));
  EXPECT_EQ(std::get<double>(s.conditions[1][0]), 500);
  EXPECT_DOUBLE_EQ(std::get<double>(s.conditions[1][1]), 1.1);
  EXPECT_EQ(std::get<double>(s.conditions[3][0]), 1000);
  const SweepSpec step = spec("grid: {nominal.shank_mass_factor: {from: 0.8, to: 1.2, step: 0.1}}\n");
  ASSERT_EQ(step.conditions.size(), 5u);  // 1.2 kept despite 0.4 / 0.1 being 3.9999...
  EXPECT_DOUBLE_EQ(std::get<double>(step.conditions[4][0]), 1.2);
}

TEST(SweepSpec, ListRowsKeepTheBaseForKeysTheyLeaveOut) {
  const SweepSpec s = spec("set: {controller.rate_hz: 700}\nlist:\n  - {controller.type: pd}\n  - {controller.rate_hz: 900}\n");
  ASSERT_EQ(s.conditions.size(), 2u);
  EXPECT_EQ(std::get<double>(s.conditions[0][1]), 700);
  EXPECT_EQ(std::get<std::string>(s.conditions[1][0]), "sosmc");
}

TEST(SweepSpec, UnknownKeyNamesFileLineAndSuggestion) {
  try {
    spec("set: {sim.cycles: 1}\ngrid:\n  controller.rate_hx: [500]\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("controller.rate_hx"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean controller.rate_hz"), std::string::npos) << m;
  }
}

// The sweep's `set:` goes through the scenario file's conversion (io/yaml_keys.h):
// a key given twice and a section given a value are errors there as in a
// scenario file. Before issue 24 the later duplicate silently won, and a
// section read as an unknown key.
TEST(SweepSpec, SetChecksDuplicateKeysAndSectionsAsAScenarioFileDoes) {
  const auto message = [](const std::string& text) {
    try {
      spec(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string twice = message("set:\n  sim:\n    cycles: 1\n    cycles: 2\ngrid: {controller.rate_hz: [500]}\n");
  EXPECT_NE(twice.find("test.yaml:4: key sim.cycles: given twice (first at line 3)"), std::string::npos) << twice;
  const std::string dotted = message("set: {sim.cycles: 1, sim.cycles: 2}\ngrid: {controller.rate_hz: [500]}\n");
  EXPECT_NE(dotted.find("key sim.cycles: given twice"), std::string::npos) << dotted;
  const std::string section = message("set: {damper: 3}\ngrid: {controller.rate_hz: [500]}\n");
  EXPECT_NE(section.find("test.yaml:1: key damper: is a section"), std::string::npos) << section;
  // And the same message as the scenario file gives for the same mistake.
  biomech::Scenario s;
  try {
    io::applyYaml(s, "damper: 3\n", "test.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), section);
  }
}

TEST(SweepSpec, WrongTypeOrRangeIsTheKeyTablesMessage) {
  EXPECT_THROW(spec("grid: {controller.rate_hz: [fast]}\n"), InputError);
  try {
    spec("grid: {controller.rate_hz: [-5]}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:1: key controller.rate_hz: expected a number in"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(spec("grid: {controller.rate_hz: [500]}\nlist: [{sim.cycles: 1}]\n"), InputError);  // two modes
}

TEST(SweepRandom, DrawsDependOnSeedAndIndexOnly) {
  const auto few = spec("set: {gait.source: library}\nrandom: {seed: 7, count: 3, keys: {nominal.shank_mass_factor: {normal: [1, 0.1]},"
                        " controller.type: {choice: [pd, smc]}, gait.speed_mps: {uniform: [1, 1.4]}}}\n");
  const auto many = spec("set: {gait.source: library}\nrandom: {seed: 7, count: 50, keys: {nominal.shank_mass_factor: {normal: [1, 0.1]},"
                         " controller.type: {choice: [pd, smc]}, gait.speed_mps: {uniform: [1, 1.4]}}}\n");
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(few.conditions[i], many.conditions[i]) << i;
  EXPECT_NE(few.hash, many.hash);
  for (const auto& c : many.conditions) {
    const double v = std::get<double>(c[2]);
    EXPECT_TRUE(v >= 1 && v < 1.4) << v;
  }
  // The hand-written distributions against their moments.
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    auto g = conditionRng(3, i);
    const double x = drawNormal(g, 2, 0.5);
    sum += x, sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 2, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.5, 0.02);
}

TEST(SweepEngine, MetricColumnsHoldEveryFlatNumberOfMetricsJson) {
  biomech::Scenario s;
  s.sim.cycles = 1;
  const auto r = biomech::run(s);
  const auto j = nlohmann::json::parse(metricsJson(s, r));
  const auto& cols = sweepMetricColumns();
  for (const auto& [k, v] : j.items())
    if (v.is_number()) {
      EXPECT_NE(std::find(cols.begin(), cols.end(), k), cols.end()) << k;
    }
}

TEST(SweepEngine, ShardsMergedEqualTheSingleRunByteForByte) {
  const SweepSpec s = spec(kGrid);
  const fs::path root = tempDir("shards");
  const std::string single = runTo(s, root / "single", 2);
  EXPECT_EQ(std::count(single.begin(), single.end(), '\n'), 7);
  MergeOptions m;
  for (size_t k = 0; k < 3; ++k) {
    runTo(s, root / "out" / std::to_string(k + 1), 1, Shard{k, 3});
    m.dirs.push_back((root / "out" / std::to_string(k + 1)).string());
  }
  m.quiet = true;
  ASSERT_EQ(mergeCommand(m), 0);
  EXPECT_EQ(slurp(root / "out" / "results.csv"), single);  // default: beside the first shard
  m.dirs.pop_back();
  EXPECT_EQ(mergeCommand(m), 2);  // a shard missing
  fs::remove_all(root);
}

TEST(SweepEngine, WalkingShardsMergeToTheWholeByteForByte) {
  // Whole-cycle walking (two strides, one evaluated) by controller: a sweep's
  // walking figures repeat byte for byte and shards merge to the whole.
  const SweepSpec s = spec(
      "set: {mode: walk, sim.cycles: 2, sim.eval_cycles: 1}\n"
      "grid:\n  controller.type: [constant, sosmc]\n");
  const fs::path root = tempDir("walk_shards");
  const std::string single = runTo(s, root / "single", 2);
  EXPECT_EQ(runTo(s, root / "again", 1), single);
  MergeOptions m;
  for (size_t k = 0; k < 2; ++k) {
    runTo(s, root / "out" / std::to_string(k + 1), 1, Shard{k, 2});
    m.dirs.push_back((root / "out" / std::to_string(k + 1)).string());
  }
  m.quiet = true;
  ASSERT_EQ(mergeCommand(m), 0);
  EXPECT_EQ(slurp(root / "out" / "results.csv"), single);
  // The walking columns are filled: two strides run, one evaluated, no fall.
  const auto header = single.substr(0, single.find('\n'));
  EXPECT_NE(header.find("grf_vertical_peak_bw"), std::string::npos);
  EXPECT_NE(single.find(",ok,"), std::string::npos) << single;
  fs::remove_all(root);
}

TEST(SweepEngine, StoppedAndResumedEqualsUninterrupted) {
  const SweepSpec s = spec(kGrid);
  const fs::path root = tempDir("resume");
  const std::string whole = runTo(s, root / "whole", 2);
  const std::string part = runTo(s, root / "cut", 2, {}, false, 2);  // stopped after two conditions
  EXPECT_EQ(std::count(part.begin(), part.end(), '\n'), 3);
  EXPECT_EQ(runTo(s, root / "cut", 2, {}, true), whole);
  fs::remove(conditionPath((root / "cut").string(), 4));  // as if killed before condition 4 was written
  std::ofstream(conditionPath((root / "cut").string(), 5) + ".tmp.123") << "{\"half";  // a killed writer's leftover
  EXPECT_EQ(runTo(s, root / "cut", 1, {}, true), whole);
  // A directory of another sweep is refused, with or without --resume.
  EXPECT_THROW(runTo(spec("grid: {controller.rate_hz: [500]}\nset: {sim.cycles: 1}\n"), root / "cut", 1), InputError);
  fs::remove_all(root);
}

TEST(SweepEngine, FailingConditionsAreRecordedAndTheRestComplete) {
  const SweepSpec s = spec(
      "set: {sim.cycles: 1, sim.eval_cycles: 1, damper.stroke_limit: error}\n"
      "list:\n"
      "  - {controller.rate_hz: 1000}\n"
      "  - {sim.eval_cycles: 3}\n"          // invalid: more evaluated cycles than cycles
      "  - {damper.length_max_mm: 205}\n"   // the run goes beyond 205 mm: stroke limit error
      "  - {controller.rate_hz: 500}\n");
  const fs::path dir = tempDir("failing");
  SweepRunOptions o;
  o.out_dir = dir.string(), o.jobs = 2, o.plots = false;
  const SweepSummary sum = runSweep(s, o);
  EXPECT_EQ(sum.ok, 2u);
  EXPECT_EQ(sum.invalid, 1u);
  EXPECT_EQ(sum.failed, 1u);
  std::istringstream csv(slurp(dir / "results.csv"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_NE(lines[1].find(",ok,\"\""), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(",invalid,\""), std::string::npos) << lines[2];
  EXPECT_NE(lines[2].find("sim.eval_cycles"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find(",failed,\"simulation failed"), std::string::npos) << lines[3];
  EXPECT_NE(lines[3].find("stroke limit"), std::string::npos) << lines[3];
  EXPECT_NE(lines[4].find(",ok,"), std::string::npos) << lines[4];
  fs::remove_all(dir);
}

TEST(SweepEngine, SameResultsTwiceAndOnOneOrTwoThreads) {
  const SweepSpec s = spec(kGrid);
  const fs::path root = tempDir("determinism");
  const std::string one = runTo(s, root / "j1", 1);
  EXPECT_EQ(runTo(s, root / "j2", 2), one);
  EXPECT_EQ(runTo(s, root / "j2", 2), one);  // again, over the first run's files
  fs::remove_all(root);
}

TEST(SweepEngine, ShardFromSlurmArrayNormalisedByTaskMin) {
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "10", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "1", 1);  // --array=1-10
  auto sh = shardFromSlurm();
  ASSERT_TRUE(sh);
  EXPECT_EQ(sh->index, 2u);
  EXPECT_EQ(sh->count, 10u);
  ::unsetenv("SLURM_ARRAY_TASK_MIN");  // --array=0-9 style
  EXPECT_EQ(shardFromSlurm()->index, 3u);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_FALSE(shardFromSlurm());
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  EXPECT_EQ(parseShard("2/3").index, 1u);
  EXPECT_THROW(parseShard("4/3"), InputError);
  EXPECT_THROW(parseShard("0/3"), InputError);
}

TEST(SweepCli, EndToEndShardsMergeAndUnknownKey) {
  const fs::path root = tempDir("cli");
  fs::create_directories(root);
  std::ofstream(root / "s.yaml") << kGrid;
  std::string out;
  for (int k = 1; k <= 2; ++k)
    ASSERT_EQ(program(fmt::format("sweep {} --shard {}/2 --out {} --jobs 2 --quiet --no-plots", (root / "s.yaml").string(), k,
                                  (root / "out" / std::to_string(k)).string()),
                      &out),
              0)
        << out;
  ASSERT_EQ(program("merge " + (root / "out/1").string() + " " + (root / "out/2").string() + " --quiet", &out), 0) << out;
  ASSERT_EQ(program(fmt::format("sweep {} --out {} --quiet", (root / "s.yaml").string(), (root / "single").string()), &out), 0)
      << out;
  EXPECT_EQ(slurp(root / "out/results.csv"), slurp(root / "single/results.csv"));
  EXPECT_TRUE(fs::exists(root / "single/sweep.yaml"));
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(root / "single/plots/rms_error_deg_vs_controller.rate_hz.png"));
  }

  std::ofstream(root / "bad.yaml") << "set: {sim.cycles: 1}\ngrid:\n  sim.cycle: [1, 2]\n";
  out.clear();
  EXPECT_EQ(program("sweep " + (root / "bad.yaml").string() + " --out " + (root / "bad").string(), &out), 2);
  EXPECT_NE(out.find("bad.yaml:3"), std::string::npos) << out;
  EXPECT_NE(out.find("did you mean sim.cycles"), std::string::npos) << out;
  fs::remove_all(root);
}
