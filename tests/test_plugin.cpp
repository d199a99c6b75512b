// Controllers from outside the library (issue 26): the C plugin loader
// (controllers/plugin_law.h), the one adapter both kinds share
// (controllers/external_law.h), and the example SOSMC plugin against the built-in.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "api/mrknee.h"
#include "base/errors.h"
#include "biomech/controller_registry.h"
#include "biomech/run.h"
#include "controllers/external_law.h"
#include "controllers/plugin_law.h"
#include "program_run.h"

namespace mrknee {
namespace {

namespace fs = std::filesystem;

biomech::Scenario withPlugin(const char* path, const std::string& params = "") {
  biomech::Scenario s;
  s.controller.type = "plugin";
  s.controller.plugin_path = path;
  s.controller.plugin_params = params;
  return s;
}

// What InputError says, or "" when nothing is thrown.
std::string refusal(const biomech::Scenario& s) {
  try {
    api::prepareScenario(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The example plugin is SosmcLaw written again operation for operation in C
// (examples/plugin/sosmc.c), compiled without contraction into FMA (x86-64's
// baseline has none), and libm's cos, sin and sqrt are the same calls: every
// double of the run is the built-in's, so the test asks for equality, not a tolerance.
void expectSameRun(const biomech::Scenario& builtin, const biomech::Scenario& plugin) {
  const api::Simulation a = api::simulate(api::prepareScenario(builtin));
  const api::Simulation b = api::simulate(api::prepareScenario(plugin));
  ASSERT_TRUE(a.result.complete) << a.result.failure;
  ASSERT_TRUE(b.result.complete) << b.result.failure;
  EXPECT_EQ(api::metricsJson(a), api::metricsJson(b));
  ASSERT_EQ(a.result.rows.size(), b.result.rows.size());
  for (size_t i = 0; i < a.result.rows.size(); ++i) {
    const biomech::SampleRow &x = a.result.rows[i], &y = b.result.rows[i];
    ASSERT_EQ(x.current_cmd_a, y.current_cmd_a) << "row " << i;
    ASSERT_EQ(x.desired_torque_nm, y.desired_torque_nm) << "row " << i;
    ASSERT_EQ(x.sliding_surface, y.sliding_surface) << "row " << i;
    ASSERT_EQ(x.knee_deg, y.knee_deg) << "row " << i;
  }
}

TEST(Plugin, TheExampleSosmcIsTheBuiltInBitForBit) {
  expectSameRun(biomech::Scenario{}, withPlugin(MRKNEE_SOSMC_PLUGIN));
}

TEST(Plugin, ItsParametersReachInit) {
  // Gains away from the defaults, so that a plugin ignoring them would differ.
  biomech::Scenario builtin;
  builtin.controller.sosmc.lambda_per_s = 12.0;
  builtin.controller.sosmc.mu2_nm = 0.35;
  expectSameRun(builtin, withPlugin(MRKNEE_SOSMC_PLUGIN, "lambda=12; mu2 = 0.35"));
}

TEST(Plugin, WalkingItIsTheBuiltInToo) {
  // Whole strides: the plugin sees the hip's acceleration and the pylon load.
  biomech::Scenario builtin;
  builtin.mode = biomech::Mode::Walk;
  builtin.sim.cycles = 3, builtin.sim.eval_cycles = 1;
  biomech::Scenario plugin = withPlugin(MRKNEE_SOSMC_PLUGIN);
  plugin.mode = builtin.mode;
  plugin.sim.cycles = 3, plugin.sim.eval_cycles = 1;
  expectSameRun(builtin, plugin);
}

TEST(Plugin, BadPluginsAreRefusedUpFrontNamingWhatIsWrong) {
  const std::string missing = (fs::temp_directory_path() / "mrknee-no-such-plugin.so").string();
  {
    const std::string e = refusal(withPlugin(missing.c_str()));
    EXPECT_NE(e.find("controller.plugin.path"), std::string::npos) << e;
    EXPECT_NE(e.find(missing), std::string::npos) << e;
    EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
  }
  const std::string no_step = refusal(withPlugin(MRKNEE_PLUGIN_NO_STEP));
  EXPECT_NE(no_step.find(MRKNEE_PLUGIN_NO_STEP), std::string::npos) << no_step;
  EXPECT_NE(no_step.find("no symbol mrknee_controller_step"), std::string::npos) << no_step;
  const std::string version = refusal(withPlugin(MRKNEE_PLUGIN_WRONG_VERSION));
  EXPECT_NE(version.find("built for mrknee_controller.h version 3, this program has version 2"), std::string::npos)
      << version;
  // A plugin of version 1 reads a measurement without damper_state: refused, saying to rebuild.
  const std::string old = refusal(withPlugin(MRKNEE_PLUGIN_OLD_VERSION));
  EXPECT_NE(old.find("built for mrknee_controller.h version 1, this program has version 2; rebuild it"),
            std::string::npos)
      << old;
  const std::string params = refusal(withPlugin(MRKNEE_SOSMC_PLUGIN, "lambda=12;gain=3"));
  EXPECT_NE(params.find("controller.plugin.params"), std::string::npos) << params;
  EXPECT_NE(params.find("unknown parameter gain"), std::string::npos) << params;
  EXPECT_NE(refusal(withPlugin("")).find("controller.plugin.path: empty"), std::string::npos);
  EXPECT_EQ(refusal(withPlugin(MRKNEE_SOSMC_PLUGIN, "lambda=12")), "");
}

TEST(Plugin, ParamsAreKeyValuePairs) {
  using P = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(controllers::parsePluginParams(" a = 1 ;b=x y;;"), (P{{"a", "1"}, {"b", "x y"}}));
  EXPECT_EQ(controllers::parsePluginParams(""), P{});
  EXPECT_EQ(controllers::parsePluginParams("a="), (P{{"a", ""}}));
  EXPECT_THROW(controllers::parsePluginParams("a=1;b"), std::invalid_argument);
  EXPECT_THROW(controllers::parsePluginParams("=1"), std::invalid_argument);
  EXPECT_THROW(controllers::parsePluginParams("a=1;a=2"), std::invalid_argument);
}

TEST(Plugin, ANanOrAnErrorStatusEndsTheRunWithItsTimeAndThePartialResult) {
  for (const char* path : {MRKNEE_PLUGIN_NAN_LATE, MRKNEE_PLUGIN_STATUS_LATE}) {
    SCOPED_TRACE(path);
    const api::Simulation sim = api::simulate(api::prepareScenario(withPlugin(path)));
    EXPECT_FALSE(sim.result.complete);
    // The plugin fails from t = 0.5 s on: the first such sample, at 1 kHz.
    EXPECT_NE(sim.result.failure.find("at t = 0.5 s: the controller failed"), std::string::npos) << sim.result.failure;
    ASSERT_FALSE(sim.result.rows.empty());
    EXPECT_NEAR(sim.result.rows.back().time_s, 0.499, 1e-9);
  }
}

TEST(Plugin, ACurrentIsClampedToTheCoilAndRecordedSo) {
  const api::Simulation sim = api::simulate(api::prepareScenario(withPlugin(MRKNEE_PLUGIN_OVER_RANGE)));
  ASSERT_TRUE(sim.result.complete) << sim.result.failure;
  const double i_max = biomech::Scenario{}.damper.i_max_a;
  for (const biomech::SampleRow& r : sim.result.rows) {
    ASSERT_EQ(r.current_cmd_a, i_max);  // the plugin asks 5 A of a 2 A coil
    ASSERT_TRUE(r.saturated);
  }
}

// The adapter alone: a torque takes the torque laws' inverse, a current the clamp, NaN the failure.
class Fixed : public controllers::ExternalController {
 public:
  explicit Fixed(controllers::ExternalCommand c) : c_(c) {}
  void reset() override { ++resets; }
  controllers::ExternalCommand step(const controllers::Measurement&) override { return c_; }
  int resets = 0;

 private:
  controllers::ExternalCommand c_;
};

TEST(ExternalLaw, ATorqueGoesThroughTheInverseAsATorqueLawsDoes) {
  const controllers::NominalModel nominal = biomech::nominalModel(biomech::Scenario{});
  auto c = std::make_shared<Fixed>(controllers::ExternalCommand{controllers::ExternalCommand::Kind::Torque, 1.5});
  const controllers::ExternalLaw law(c, nominal, {});
  EXPECT_EQ(c->resets, 1);
  controllers::Measurement m;
  m.knee_rad = 0.4, m.knee_d = 2.0;
  controllers::LawMemory mem;
  const controllers::ControlOutput out = law.compute(m, mem);
  const controllers::ControlOutput want = controllers::torqueToCurrent(nominal, 1.5, m.knee_rad, m.knee_d);
  // A flexing knee (knee_d > 0): an extending torque resists it, so the case has a current to compare.
  EXPECT_GT(want.current_cmd_a, 0.0);
  EXPECT_EQ(out.current_cmd_a, want.current_cmd_a);
  EXPECT_EQ(out.desired_torque_nm, 1.5);
  EXPECT_TRUE(std::isnan(out.sliding_surface));
}

// Records the damper state each sample's measurement carries.
class DamperStates : public controllers::ExternalController {
 public:
  void reset() override { z_mm.clear(); }
  controllers::ExternalCommand step(const controllers::Measurement& m) override {
    z_mm.push_back(m.damper_state.z_mm);
    return {controllers::ExternalCommand::Kind::Current, 0.5};
  }
  std::vector<double> z_mm;
};

TEST(Plugin, ItGetsTheBoucWenStateTheBuiltInLawsGet) {
  // Header version 2: the measurement's damper_state, which the built-in torque
  // laws' inverse reads (controllers/laws.cpp), reaches the plugin as it is.
  biomech::Scenario s = withPlugin(MRKNEE_PLUGIN_ECHO_DAMPER);  // 0.5 A, z as its sliding surface
  s.damper.model = actuators::DamperModel::BoucWen;
  s.sim.cycles = 1, s.sim.eval_cycles = 1;
  const api::PreparedScenario p = api::prepareScenario(s);
  const api::Simulation plugin = api::simulate(p);
  auto recorded = std::make_shared<DamperStates>();
  const api::Simulation in_process = api::simulate(p, recorded, "recorder");
  ASSERT_TRUE(plugin.result.complete && in_process.result.complete);
  ASSERT_EQ(plugin.result.rows.size(), recorded->z_mm.size());
  double largest = 0;
  for (size_t i = 0; i < recorded->z_mm.size(); ++i) {
    ASSERT_EQ(plugin.result.rows[i].sliding_surface, recorded->z_mm[i]) << "row " << i;
    largest = std::max(largest, std::abs(recorded->z_mm[i]));
  }
  EXPECT_GT(largest, 0.0);  // the hysteresis variable moves: a zero field would pass the loop above
}

TEST(ExternalLaw, NanIsAFailureNotACommand) {
  auto c = std::make_shared<Fixed>(
      controllers::ExternalCommand{controllers::ExternalCommand::Kind::Current, std::numeric_limits<double>::quiet_NaN()});
  const controllers::ExternalLaw law(c, controllers::NominalModel{}, {});
  controllers::LawMemory mem;
  EXPECT_THROW(law.compute(controllers::Measurement{}, mem), controllers::ExternalControllerError);
}

TEST(Plugin, TheProgramExitsTwoOnABadPluginAndWritesNothing) {
  const fs::path out = fs::temp_directory_path() / "mrknee-plugin-refused";
  fs::remove_all(out);
  const testing::ProgramRun r = testing::runProgram(std::string("simulate --set controller.type=plugin --set "
                                                                "controller.plugin.path=") +
                                                    MRKNEE_PLUGIN_NO_STEP + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("mrknee_controller_step"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Plugin, TheProgramExitsThreeOnAFailingPluginAndKeepsThePartialTimeSeries) {
  const fs::path out = fs::temp_directory_path() / "mrknee-plugin-failed";
  fs::remove_all(out);
  const testing::ProgramRun r = testing::runProgram(std::string("simulate --set controller.type=plugin --set "
                                                                "controller.plugin.path=") +
                                                    MRKNEE_PLUGIN_NAN_LATE + " --out " + out.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("at t = 0.5 s: the controller failed"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "timeseries.csv")) << r.output;
  fs::remove_all(out);
}

TEST(Plugin, CompareTakesAPluginBesideTheBuiltInLaws) {
  const fs::path out = fs::temp_directory_path() / "mrknee-plugin-compare";
  fs::remove_all(out);
  const testing::ProgramRun r = testing::runProgram(std::string("compare --quiet --controllers sosmc,plugin:") +
                                                    MRKNEE_SOSMC_PLUGIN + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // compare.csv: a header, then one row per controller, its name first.
  std::istringstream csv(testing::slurp(out / "compare.csv"));
  std::string header, builtin, plugin;
  std::getline(csv, header), std::getline(csv, builtin), std::getline(csv, plugin);
  ASSERT_EQ(builtin.rfind("sosmc,", 0), 0u) << builtin;
  ASSERT_EQ(plugin.rfind("plugin-mrknee_sosmc_plugin,", 0), 0u) << plugin;
  EXPECT_EQ(builtin.substr(builtin.find(',')), plugin.substr(plugin.find(',')));  // the same figures
  EXPECT_TRUE(fs::exists(out / "plugin-mrknee_sosmc_plugin" / "metrics.json"));
  fs::remove_all(out);
}

// The metrics of a results.csv row: the columns after the swept keys (the first
// metric is evaluated_cycles, io/metric_fields.h).
std::string metricsOf(const std::string& header, const std::string& row) {
  size_t commas = 0;
  for (size_t i = 0; i < header.find(",evaluated_cycles"); ++i) commas += header[i] == ',';
  size_t at = 0;
  for (size_t k = 0; k <= commas; ++k) at = row.find(',', at) + 1;
  return row.substr(at);
}

TEST(Plugin, ASweepRunsOneInstancePerJobAndResumesToTheSameResults) {
  const fs::path dir = fs::temp_directory_path() / "mrknee-plugin-sweep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "set: {sim.cycles: 1, sim.eval_cycles: 1, controller.plugin.path: " << MRKNEE_SOSMC_PLUGIN
                                << "}\nlist:\n  - {controller.type: sosmc, controller.sosmc.lambda_per_s: 12}\n"
                                   "  - {controller.type: plugin, controller.plugin.params: \"lambda=12\"}\n"
                                   "  - {controller.type: sosmc}\n  - {controller.type: plugin}\n";
  const std::string args = "sweep " + (dir / "s.yaml").string() + " --jobs 2 --quiet --no-plots --out " + (dir / "out").string();
  const testing::ProgramRun r = testing::runProgram(args);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string results = testing::slurp(dir / "out" / "results.csv");
  std::istringstream csv(results);
  std::string header, row[4];
  std::getline(csv, header);
  for (std::string& x : row) std::getline(csv, x);
  // Two plugin instances ran beside the built-in on two threads, each its own state.
  EXPECT_EQ(metricsOf(header, row[0]), metricsOf(header, row[1]));
  EXPECT_EQ(metricsOf(header, row[2]), metricsOf(header, row[3]));
  EXPECT_NE(metricsOf(header, row[0]), metricsOf(header, row[2]));  // the parameter took effect
  const testing::ProgramRun again = testing::runProgram(args + " --resume");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(testing::slurp(dir / "out" / "results.csv"), results);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrknee
