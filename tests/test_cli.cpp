// Test 6: end to end through the program, and the scenario format.
#include <gtest/gtest.h>

#include "program_run.h"
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <functional>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

#include "base/errors.h"
#include "biomech/scenario_keys.h"
#include "io/metric_fields.h"
#include "io/outputs.h"
#include "io/scenario_yaml.h"

namespace fs = std::filesystem;
using namespace mrknee;

namespace {
using mrknee::testing::runProgram;
using Result = mrknee::testing::ProgramRun;

using mrknee::testing::slurp;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mrknee_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(Cli, SimulateDefaultWritesEveryFileWithPlausibleMetrics) {
  const fs::path out = tempDir("default");
  const Result r = runProgram("simulate --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("max positive knee error"), std::string::npos);
  for (const char* f : {"scenario.yaml", "timeseries.csv", "motion.mot", "metrics.json", "run.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;

  const std::string csv = slurp(out / "timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header,
            "time_s,gait_percent,thigh_deg,shank_deg,knee_deg,knee_ref_deg,error_deg,current_cmd_A,current_A,"
            "damper_length_mm,damper_velocity_mm_s,damper_force_N,knee_torque_Nm,desired_torque_Nm");
  // Header and one row per 1 kHz sample over 3 cycles of 1 s: t = 0 to 2.999 s
  // (the run ends at 3 s, before the sample there).
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3000);

  const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
  for (const char* k : {"max_pos_error_deg", "max_neg_error_deg", "rms_error_deg", "peak_knee_flexion_deg",
                        "peak_knee_flexion_pct", "damper_length_min_mm", "damper_length_max_mm", "peak_damper_force_N",
                        "electrical_energy_J", "saturated_fraction"})
    EXPECT_TRUE(m.contains(k)) << k;
  // The reference peaks at 66 deg at 71 % (Camargo normal); the brake follows it.
  EXPECT_GE(m["peak_knee_flexion_deg"].get<double>(), 50.0);
  EXPECT_LE(m["peak_knee_flexion_deg"].get<double>(), 75.0);
  EXPECT_NEAR(m["peak_knee_flexion_pct"].get<double>(), 70.0, 8.0);
  EXPECT_TRUE(m["complete"].get<bool>());
  const double sat = m["saturated_fraction"].get<double>();
  EXPECT_GE(sat, 0.0);
  EXPECT_LE(sat, 1.0);

  const fs::path again = tempDir("again");
  const Result r2 = runProgram("simulate " + (out / "scenario.yaml").string() + " --quiet --out " + again.string());
  ASSERT_EQ(r2.status, 0) << r2.output;
  // The resolved scenario reruns byte for byte (run.json alone holds the clock).
  for (const char* f : {"metrics.json", "timeseries.csv", "motion.mot", "scenario.yaml"})
    EXPECT_EQ(slurp(again / f), slurp(out / f)) << f;
  EXPECT_NE(slurp(out / "motion.mot").find("endheader\ntime\thip_flexion_r\tknee_angle_r"), std::string::npos);
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST(Cli, BadKeyIsExitTwoWithFileLineAndSuggestion) {
  const fs::path dir = tempDir("bad");
  fs::create_directories(dir);
  const fs::path file = dir / "bad.yaml";
  std::ofstream(file) << "sim:\n  cycles: 2\n  cycels: 3\n";
  const Result r = runProgram("simulate " + file.string() + " --out " + (dir / "run").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.yaml:3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sim.cycels"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("did you mean sim.cycles"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "run"));  // nothing written on bad input
  fs::remove_all(dir);
}

TEST(Cli, SetWithABadValueIsExitTwo) {
  const Result r = runProgram("simulate --set controller.rate_hz=fast --out /nonexistent/never");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("controller.rate_hz"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("expected a number"), std::string::npos) << r.output;
}

TEST(ScenarioFormat, ResolvedYamlRoundTripsEveryKey) {
  biomech::Scenario changed;
  changed.controller.rate_hz = 200;
  changed.linkage.psi0_rad = 0.1;
  changed.damper.tau_s = 0.004;
  const std::string yaml = io::scenarioToYaml(changed);
  biomech::Scenario back;
  io::applyYaml(back, yaml, "roundtrip");
  for (const auto& k : biomech::scenarioKeys())
    EXPECT_EQ(biomech::formatValue(k.get(back)), biomech::formatValue(k.get(changed))) << k.key;
}

TEST(ScenarioFormat, OutOfRangeAndWrongTypeNameTheKeyAndLine) {
  biomech::Scenario s;
  try {
    io::applyYaml(s, "damper:\n  tau_s: -1\n", "x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml:2: key damper.tau_s: expected a number in"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(io::applyYaml(s, "sim: {cycles: two}\n", "x.yaml"), InputError);
  EXPECT_THROW(io::applyYaml(s, "controller: {type: pid}\n", "x.yaml"), InputError);
  EXPECT_THROW(io::applyYaml(s, "[1, 2]\n", "x.yaml"), InputError);
  EXPECT_THROW(io::applyYaml(s, "a: [\n", "x.yaml"), InputError);
}

TEST(Cli, StrokeLimitIsReportedOrAnError) {
  // The default run reaches about 225 mm near 71 % (Geometry tests); a 220 mm
  // limit is passed once per swing.
  const fs::path out = tempDir("stroke");
  const Result rep = runProgram("simulate --quiet --set damper.length_max_mm=220 --out " + out.string());
  ASSERT_EQ(rep.status, 0) << rep.output;
  const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
  ASSERT_EQ(m["stroke_limit_events"].size(), 3u);  // one per cycle
  for (const auto& e : m["stroke_limit_events"]) {
    EXPECT_EQ(e["limit"], "max");
    EXPECT_GT(e["length_mm"].get<double>(), 220.0);
    EXPECT_NEAR(e["gait_percent"].get<double>(), 66, 6);
  }
  // As an error: a stroke the gait itself cannot fit is refused before simulating
  // (exit 2); one the gait fits but the simulated knee exceeds stops the run (exit 3).
  const Result refused = runProgram("simulate --set damper.length_max_mm=220 --set damper.stroke_limit=error --out " +
                                    (out / "refused").string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("the gait needs damper lengths"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(out / "refused"));
  const Result err = runProgram("simulate --set controller.type=constant --set damper.length_max_mm=228 "
                                "--set damper.stroke_limit=error --out " + (out / "err").string());
  EXPECT_EQ(err.status, 3) << err.output;
  EXPECT_NE(err.output.find("beyond its stroke limit (max 228 mm)"), std::string::npos) << err.output;
  EXPECT_NE(err.output.find("% of the cycle"), std::string::npos) << err.output;
  const auto me = nlohmann::json::parse(slurp(out / "err" / "metrics.json"));
  EXPECT_FALSE(me["complete"].get<bool>());
  EXPECT_GT(me["samples_recorded"].get<int>(), 0);
  fs::remove_all(out);
}

// api::prepareScenario is the one place a scenario is checked (api/mrknee.h):
// compare, render and sweep go through it as simulate does, so a stroke the
// gait cannot fit is refused before anything runs there too. Before issue 24
// they called biomech::describe, skipped the stroke check and simulated.
TEST(Cli, EveryPathRefusesAStrokeTheGaitCannotFit) {
  const fs::path out = tempDir("stroke_paths");
  const std::string too_short = "--set damper.length_max_mm=220 --set damper.stroke_limit=error --set sim.cycles=1";
  const Result cmp = runProgram("compare --controllers pd --quiet " + too_short + " --out " + (out / "compare").string());
  EXPECT_EQ(cmp.status, 2) << cmp.output;
  EXPECT_NE(cmp.output.find("the gait needs damper lengths"), std::string::npos) << cmp.output;
  EXPECT_FALSE(fs::exists(out / "compare"));
  const Result ren = runProgram("render --quiet " + too_short + " --out " + (out / "r.png").string());
  EXPECT_EQ(ren.status, 2) << ren.output;
  EXPECT_NE(ren.output.find("the gait needs damper lengths"), std::string::npos) << ren.output;
  EXPECT_FALSE(fs::exists(out / "r.png"));
  fs::create_directories(out);
  {
    std::ofstream(out / "s.yaml") << "set: {damper.length_max_mm: 220, damper.stroke_limit: error, sim.cycles: 1}\n"
                                     "grid: {controller.type: [pd]}\n";
  }
  const Result swp = runProgram("sweep " + (out / "s.yaml").string() + " --quiet --no-plots --out " + (out / "sweep").string());
  const std::string csv = slurp(out / "sweep" / "results.csv");
  EXPECT_NE(csv.find(",invalid,"), std::string::npos) << csv << swp.output;
  EXPECT_NE(csv.find("the gait needs damper lengths"), std::string::npos) << csv;
  fs::remove_all(out);
}

TEST(Cli, CompareWritesOneRowPerControllerAndRefusesUnknownOnes) {
  const fs::path out = tempDir("compare");
  const Result r = runProgram("compare --controllers sosmc,fsm --jobs 2 --set sim.cycles=2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("sosmc"), std::string::npos);
  const std::string csv = slurp(out / "compare.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(csv.find("\nsosmc,ok,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nfsm,ok,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out / "fsm" / "timeseries.csv"));
  // The same scenario as simulate: the compare run of sosmc is the simulate run.
  const fs::path single = tempDir("single");
  ASSERT_EQ(runProgram("simulate --quiet --set sim.cycles=2 --out " + single.string()).status, 0);
  EXPECT_EQ(slurp(single / "timeseries.csv"), slurp(out / "sosmc" / "timeseries.csv"));
  const Result bad = runProgram("compare --controllers sosmc,lqr --out " + (out / "bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("--controllers: no controller lqr"), std::string::npos) << bad.output;  // the option set
  fs::remove_all(out);
  fs::remove_all(single);
}

TEST(ScenarioFormat, EverySectionAppearsOnce) {
  // A section opened twice would make the second silently replace the first.
  const YAML::Node root = YAML::Load(io::scenarioToYaml(biomech::Scenario{}));
  std::set<std::string> seen;
  for (const auto& kv : root) EXPECT_TRUE(seen.insert(kv.first.as<std::string>()).second) << kv.first.as<std::string>();
  size_t keys = 0;
  std::function<void(const YAML::Node&)> count = [&](const YAML::Node& n) {
    for (const auto& kv : n) kv.second.IsMap() ? count(kv.second) : void(++keys);
  };
  count(root);
  EXPECT_EQ(keys, biomech::scenarioKeys().size() + 1);  // + mrknee_version
}

TEST(Cli, WalkingRunWritesTheWalkingMetrics) {
  const fs::path out = tempDir("walk");
  const Result r = runProgram(
      "simulate --quiet --set mode=swing --set gait.source=library --set gait.speed_mps=1.3 --set gait.cycle_s=0 "
      "--set controller.type=pd-ct --set controller.actuator=ideal-torque --set sim.cycles=2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
  for (const char* k : {"min_toe_clearance_mm", "trips", "heel_strike_knee_velocity_deg_s", "peak_contact_force_N"})
    EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_TRUE(m["trips"].empty());
  EXPECT_GT(m["min_toe_clearance_mm"].get<double>(), 0.0);
  // gait.cycle_s = 0 resolves to the interpolated gait's stride time, recorded in scenario.yaml.
  const YAML::Node sc = YAML::LoadFile((out / "scenario.yaml").string());
  const double cycle = sc["gait"]["cycle_s"].as<double>();
  EXPECT_GT(cycle, 0.89);  // between Camargo fast (0.892 s) and normal (1.147 s)
  EXPECT_LT(cycle, 1.147);
  fs::remove_all(out);
}

TEST(Cli, GaitShowWritesACurveThatLoadsBackAsAGaitFile) {
  const fs::path dir = tempDir("gaitshow");
  fs::create_directories(dir);
  const fs::path csv = dir / "camargo.csv";
  ASSERT_EQ(runProgram("gait show camargo2021-normal --out " + csv.string()).status, 0);
  const std::string text = slurp(csv);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 102);
  const Result sim = runProgram("simulate --quiet --set gait.file=" + csv.string() + " --set sim.cycles=2 --out " +
                                (dir / "run").string());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const auto m = nlohmann::json::parse(slurp(dir / "run" / "metrics.json"));
  EXPECT_NEAR(m["peak_knee_flexion_deg"].get<double>(), 65.4, 1.0);  // as from the built-in itself
  EXPECT_EQ(runProgram("gait show library --speed 3").status, 2);
  EXPECT_EQ(runProgram("simulate --set gait.file=/nonexistent.csv").status, 2);
  fs::remove_all(dir);
}

TEST(Cli, GaitSinesRefitsTheSeedsFormToMeasuredData) {
  const Result r = runProgram("gait sines camargo2021-normal");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("i,a1i,a2i,a3i,b1i,b2i,b3i"), std::string::npos);
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1 + 1 + 6 + 1);
  // The six sines reproduce the measured curves well within the 0.5 deg the built-ins meet.
  const auto pos = r.output.find("fit RMS: theta1 ");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_LT(std::stod(r.output.substr(pos + 16)), 0.5);
}

// Sensor noise comes from a seeded generator recorded in scenario.yaml: the same
// seed repeats the run byte for byte, another seed changes it.
TEST(Cli, NoisyRunsRepeatWithTheirSeed) {
  const std::string noisy = " --quiet --set sim.cycles=1 --set sensor.noise_deg=0.2 --set sensor.seed=";
  const fs::path a = tempDir("noise_a"), b = tempDir("noise_b"), c = tempDir("noise_c");
  ASSERT_EQ(runProgram("simulate" + noisy + "7 --out " + a.string()).status, 0);
  ASSERT_EQ(runProgram("simulate" + noisy + "7 --out " + b.string()).status, 0);
  ASSERT_EQ(runProgram("simulate" + noisy + "8 --out " + c.string()).status, 0);
  EXPECT_EQ(slurp(a / "timeseries.csv"), slurp(b / "timeseries.csv"));
  EXPECT_EQ(slurp(a / "metrics.json"), slurp(b / "metrics.json"));
  EXPECT_NE(slurp(a / "timeseries.csv"), slurp(c / "timeseries.csv"));
  EXPECT_NE(slurp(a / "scenario.yaml").find("seed: 7"), std::string::npos);
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

// metrics.json's scalar metrics are the one table's (io/metric_fields.h), in
// its order, each from its own member; the table has no name twice.
TEST(Cli, MetricsJsonWritesTheTableOfMetricsInItsOrder) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Swing;  // no per-cycle section, which would need recorded samples
  biomech::RunResult r;
  r.complete = true;
  const auto& fields = io::metricFields();
  for (size_t i = 0; i < fields.size(); ++i) r.metrics.*fields[i].member = 0.5 + static_cast<double>(i);
  const auto j = nlohmann::ordered_json::parse(io::metricsJson(s, r));
  std::vector<std::string> keys;
  for (const auto& kv : j.items()) keys.push_back(kv.key());
  const auto at = std::find(keys.begin(), keys.end(), "evaluated_cycles");
  ASSERT_NE(at, keys.end());
  for (size_t i = 0; i < fields.size(); ++i) {
    ASSERT_LT(static_cast<size_t>(at - keys.begin()) + 1 + i, keys.size());
    EXPECT_EQ(*(at + 1 + static_cast<long>(i)), fields[i].name);
    EXPECT_EQ(j[fields[i].name].get<double>(), 0.5 + static_cast<double>(i)) << fields[i].name;
    EXPECT_EQ(&io::metricField(fields[i].name), &fields[i]) << fields[i].name << " is in the table twice";
  }
  EXPECT_THROW(io::metricField("no_such_metric"), std::logic_error);
}
