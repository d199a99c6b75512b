// The damper commands end to end, the record reader's errors, and a simulation
// with every damper law.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/errors.h"
#include "biomech/run.h"
#include "io/damper_data.h"
#include "io/plot.h"
#include "io/scenario_yaml.h"
#include "program_run.h"

namespace fs = std::filesystem;
using namespace mrknee;
using mrknee::testing::runProgram;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mrknee_test_damper_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using mrknee::testing::slurp;

// The error message of parsing `text`, "" when it parses.
std::string parseError(const std::string& text) {
  try {
    io::parseDamperRecord(text, "rig.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string rows(int n, double t0 = 0) {
  std::string s;
  for (int k = 0; k < n; ++k) s += std::to_string(t0 + 0.01 * k) + "," + std::to_string(std::sin(0.1 * k)) + ",1,5\n";
  return s;
}

}  // namespace

TEST(DamperRecord, BadFilesNameTheLineAndColumn) {
  const std::string header = "time_s,displacement_mm,current_A,force_N\n";
  EXPECT_NE(parseError("time_s,displacement_mm,current_A\n" + rows(20)).find("rig.csv:1: column force_N: missing"),
            std::string::npos);
  EXPECT_NE(parseError("displacement_mm,current_A,force_N\n1,1,1\n").find("column time_s: missing"), std::string::npos);
  EXPECT_NE(parseError(header + rows(3) + "0.5,nan,1,5\n" + rows(20, 1)).find("rig.csv:5: column displacement_mm: not a finite number"),
            std::string::npos);
  EXPECT_NE(parseError(header + rows(3) + "0.01,0,1,5\n" + rows(20, 1)).find("rig.csv:5: column time_s: time does not increase"),
            std::string::npos);
  EXPECT_NE(parseError(header + rows(5)).find("too few rows: 5"), std::string::npos);
  EXPECT_NE(parseError(header + "0,1,1\n" + rows(20, 1)).find("rig.csv:2: column force_N: missing value"), std::string::npos);
  EXPECT_EQ(parseError("# a comment\n" + header + rows(20)), "");
}

TEST(DamperRecord, VelocityByDifferencesIsSecondOrder) {
  // Exact for a parabola on an uneven grid; for the seed's test (15 mm, 1 Hz) at
  // 200 samples a cycle the error is of order A w^3 h^2 / 6 = 0.02 mm/s.
  std::vector<double> t, x;
  for (int k = 0; k < 50; ++k) t.push_back(0.01 * k + 0.003 * std::sin(k)), x.push_back(3 * t.back() * t.back() - t.back() + 2);
  const auto v = io::velocityByDifferences(t, x);
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(v[k], 6 * t[k] - 1, 1e-9);
  t.clear(), x.clear();
  const double w = 2 * M_PI;
  for (int k = 0; k <= 200; ++k) t.push_back(k / 200.0), x.push_back(15 * std::sin(w * t.back()));
  const auto vs = io::velocityByDifferences(t, x);
  double worst = 0;
  for (size_t k = 1; k + 1 < t.size(); ++k) worst = std::max(worst, std::abs(vs[k] - 15 * w * std::cos(w * t[k])));
  std::printf("  velocity by differences, 15 mm 1 Hz at 200 samples: worst %.3g mm/s inside\n", worst);
  EXPECT_LT(worst, 15 * w * w * w / 6 / 200 / 200 * 1.01);
}

TEST(DamperCommand, IdentifyWritesASectionThatLoadsAsAScenario) {
  const fs::path d = tempDir("identify");
  const auto gen = runProgram("damper curve --model bingham --currents 0,1,2 --noise-n 0.5 --out " + (d / "test").string());
  ASSERT_EQ(gen.status, 0) << gen.output;
  if (io::gnuplotAvailable()) {
    for (const char* f : {"force_displacement.png", "force_displacement.svg", "force_velocity.png", "force_velocity.svg"})
      EXPECT_TRUE(fs::exists(d / "test" / f)) << f;
  }
  const auto fit = runProgram("damper identify " + (d / "test" / "curve.csv").string() + " --model bingham --out " +
                              (d / "damper.yaml").string());
  ASSERT_EQ(fit.status, 0) << fit.output;
  EXPECT_NE(fit.output.find("Residual RMS"), std::string::npos);
  biomech::Scenario s;
  io::applyYaml(s, slurp(d / "damper.yaml"), "damper.yaml");
  EXPECT_EQ(s.damper.model, actuators::DamperModel::Bingham);
  const auto truth = actuators::seedBinghamParams();
  EXPECT_NEAR(s.damper.bingham.fc_b_n_per_a, truth.fc_b_n_per_a, 0.5);
  EXPECT_NEAR(s.damper.bingham.c0_a_ns_per_mm, truth.c0_a_ns_per_mm, 0.01);
  fs::remove_all(d);
}

TEST(DamperCommand, BadDataExitsTwoNamingFileLineColumn) {
  const fs::path d = tempDir("bad");
  std::ofstream(d / "rig.csv") << "time_s,displacement_mm,current_A,force_N\n" << rows(3) << "0.5,1,abc,5\n" << rows(20, 1);
  const auto r = runProgram("damper identify " + (d / "rig.csv").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("rig.csv:5: column current_A: not a finite number: 'abc'"), std::string::npos) << r.output;
  const auto m = runProgram("damper identify " + (d / "rig.csv").string() + " --model coulomb");
  EXPECT_EQ(m.status, 2);
  fs::remove_all(d);
}

TEST(DamperSimulation, RunsWithEveryLaw) {
  // One cycle of the seed's bench with each law under the default SOSMC: it
  // completes and tracks the swing about as the seed reports (9.4 deg worst,
  // Fig. 21); the bound, 15 deg, says "plausible", not "as good".
  for (const char* model : {"sigmoid", "bingham", "bouc-wen"}) {
    biomech::Scenario s;
    io::applySet(s, std::string("damper.model=") + model);
    s.sim.cycles = 1;
    const auto r = biomech::run(s);
    ASSERT_TRUE(r.complete) << model << ": " << r.failure;
    const auto& m = r.metrics;
    std::printf("  %-8s swing max %+.2f/%+.2f deg, RMS %.2f deg, peak force %.1f N, %lld steps\n", model,
                m.swing_max_pos_error_deg, m.swing_max_neg_error_deg, m.swing_rms_error_deg, m.peak_damper_force_n,
                r.integrator_steps);
    EXPECT_TRUE(std::isfinite(m.swing_rms_error_deg));
    EXPECT_LT(std::max(m.swing_max_pos_error_deg, -m.swing_max_neg_error_deg), 15.0) << model;
    EXPECT_GT(m.peak_damper_force_n, 20.0) << model;
  }
}

TEST(DamperSimulation, SaturatingSigmoidRuns) {
  biomech::Scenario s;
  io::applySet(s, "damper.sigmoid.current_dependence=saturating");
  s.sim.cycles = 1;
  const auto r = biomech::run(s);
  ASSERT_TRUE(r.complete) << r.failure;
  EXPECT_LT(r.metrics.swing_max_pos_error_deg, 15.0);
}
