// mrknee geometry: hinge-linkage variants over the reference gait (MODEL.md,
// "Hinge linkage"), through geometry/variants.h, and end to end through the program.
#include <gtest/gtest.h>

#include "program_run.h"
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "actuators/damper_law.h"
#include "actuators/sigmoid.h"
#include "api/mrknee.h"
#include "base/errors.h"
#include "base/units.h"
#include "biomech/scenario.h"
#include "geometry/variants.h"

namespace fs = std::filesystem;
using namespace mrknee;

namespace {

// The default scenario's gait and damper law, as `mrknee geometry` feeds them.
struct Fixture {
  biomech::Scenario s;
  biomech::ResolvedGait gait = biomech::resolveGait(s);
  geometry::GaitContext context() const {
    const gaits::FourierSeries& knee = gait.curves.knee_deg;
    const actuators::SigmoidParams law = s.damper.law;
    return {[&knee](double p) {
              const auto e = knee.eval(p);
              return geometry::KneeAtPhase{e.value, e.d1};
            },
            gait.cycle_s,
            [law](double i, double x, double v) { return actuators::sigmoidForce(law, i, x, v); }};
  }
  geometry::VariantSpec spec(const std::string& name, double psi0_deg = 0.0) const {
    geometry::VariantSpec v{name, s.linkage, s.damper.length_min_m, s.damper.length_max_m, s.damper.ref_length_m,
                            s.damper.i_max_a};
    v.linkage.psi0_rad = psi0_deg * kRadPerDeg;
    return v;
  }
};
}  // namespace

TEST(GeometryVariants, SeedLengthRangeAndMomentArmMatchTheClosedForm) {
  const Fixture f;
  const geometry::VariantReport r = geometry::analyzeVariant(f.spec("seed"), f.context());
  ASSERT_GE(r.cycle.size(), 100u);  // 1 % or finer
  double lmin = INFINITY, lmax = -INFINITY;
  for (const auto& c : r.cycle) {
    const double phi = c.knee_deg * kRadPerDeg;
    const double l = geometry::damperLengthCosineLaw(f.s.linkage, phi);
    EXPECT_NEAR(c.length_m, l, 1e-9);
    EXPECT_NEAR(c.moment_arm_m, geometry::momentArmCosineLaw(f.s.linkage, phi), 1e-9);
    lmin = std::min(lmin, l);
    lmax = std::max(lmax, l);
  }
  EXPECT_NEAR(r.length_min_m, lmin, 1e-9);
  EXPECT_NEAR(r.length_max_m, lmax, 1e-9);
  EXPECT_NEAR(r.stroke_needed_m, lmax - lmin, 1e-9);
  // MODEL.md: with psi0 = 0 no length is below lCD - lCB = 195 mm.
  EXPECT_GE(r.length_min_m, 0.195 - 1e-12);
  for (const auto& a : r.arm)
    EXPECT_NEAR(a.moment_arm_m, geometry::momentArmCosineLaw(f.s.linkage, a.knee_deg * kRadPerDeg), 1e-9);
  EXPECT_NEAR(r.arm.back().knee_deg, r.knee_max_deg + 10, 1e-9);
  EXPECT_NEAR(r.arm_60_m, geometry::momentArmCosineLaw(f.s.linkage, 60 * kRadPerDeg), 1e-12);
  EXPECT_NEAR(r.arm_60_m, 0.042, 0.001);  // MODEL.md: about 42 mm at 60 deg
  EXPECT_TRUE(r.fits);  // the default damper's 190 to 235 mm leaves a margin (actuators/damper_element.h)
}

TEST(GeometryVariants, ToggleInsideTheRangeOfMotionIsWarned) {
  const Fixture f;
  // psi = phi - 30 deg passes 0 at 30 deg; psi = phi + 150 deg passes 180 deg at 30 deg.
  for (double psi0 : {-30.0, 150.0}) {
    const auto r = geometry::analyzeVariant(f.spec("toggler", psi0), f.context());
    ASSERT_TRUE(r.toggle_deg.has_value()) << psi0;
    EXPECT_NEAR(*r.toggle_deg, 30.0, 1e-6);
    const std::string w = geometry::toggleWarning(r);
    EXPECT_NE(w.find("toggler"), std::string::npos) << w;
    EXPECT_NE(w.find("30.0 deg"), std::string::npos) << w;
  }
  // psi0 = 15 deg keeps psi between 15 deg and the gait's peak + 15 deg: no toggle.
  const auto ok = geometry::analyzeVariant(f.spec("offset", 15.0), f.context());
  EXPECT_FALSE(ok.toggle_deg.has_value());
  EXPECT_EQ(geometry::toggleWarning(ok), "");
}

TEST(GeometryVariants, ShortStrokeIsFlagged) {
  const Fixture f;
  geometry::VariantSpec v = f.spec("short");
  v.length_min_m = 0.200;  // 10 mm of stroke against the ~30 mm the gait needs
  v.length_max_m = 0.210;
  const auto r = geometry::analyzeVariant(v, f.context());
  EXPECT_FALSE(r.fits);
  EXPECT_GT(r.stroke_needed_m, r.stroke_available_m);
  EXPECT_NEAR(r.stroke_available_m, 0.010, 1e-12);
  EXPECT_NE(geometry::strokeWarning(r).find("short"), std::string::npos);
  EXPECT_EQ(geometry::strokeWarning(geometry::analyzeVariant(f.spec("seed"), f.context())), "");
}

TEST(GeometryVariants, BrakingAtImaxExceedsZeroAmpsWhereTheDamperLengthens) {
  const Fixture f;
  const auto r = geometry::analyzeVariant(f.spec("seed"), f.context());
  const auto& law = f.s.damper.law;
  int checked = 0;
  for (const auto& c : r.cycle) {
    if (c.rate_m_s <= 0) continue;
    // F = Fm tanh(a u / 2) + C0 u + f0 rises with I only where b1 tanh(a u / 2) > -b2
    // (MODEL.md's lines: f0 falls with I), i.e. once u = v + k x is past a fraction
    // of a mm/s; the law's k x shifts u from the lengthening rate v.
    const double x_mm = (c.length_m - f.s.damper.ref_length_m) * 1e3;
    const double u = c.rate_m_s * 1e3 + law.k_per_s * x_mm;
    if (law.b1_n_per_a * std::tanh(law.a_s_per_mm * u / 2) <= -law.b2_n_per_a) continue;
    EXPECT_GT(std::abs(c.braking_imax_nm), std::abs(c.braking0_nm)) << c.gait_pct;
    EXPECT_GT(c.braking_imax_nm, c.braking0_nm) << c.gait_pct;
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(r.max_braking_imax_nm, r.max_braking0_nm);
}

namespace {
using mrknee::testing::ProgramRun;
using mrknee::testing::runProgram;
const fs::path kExamples = fs::path(__FILE__).parent_path().parent_path() / "examples" / "geometry";

// The subcommand is wired into the program by cli/commands.cpp; until then, skip.
// `mrknee geometry --help` exits 0 either way (CLI11 answers --help before it
// rejects the unknown word), so look for the subcommand's own usage line.
bool haveGeometryCommand() {
  const ProgramRun r = runProgram("geometry --help");
  return r.status == 0 && r.output.find("geometry [OPTIONS]") != std::string::npos;
}
}  // namespace

TEST(GeometryVariants, CliWritesOneRowPerVariant) {
  if (!haveGeometryCommand()) GTEST_SKIP() << "mrknee has no geometry subcommand yet";
  const fs::path out = fs::temp_directory_path() / ("mrknee_test_geometry_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const ProgramRun r = runProgram("geometry " + (kExamples / "variants.yaml").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("toggle-psi0-minus30"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("mrknee sweep"), std::string::npos) << r.output;
  std::ifstream csv(out / "geometry.csv");
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 1u + 5u);  // header and the five variants of the example
  EXPECT_EQ(rows[1].rfind("seed,", 0), 0u) << rows[1];
  EXPECT_TRUE(fs::exists(out / "curves.csv"));
  EXPECT_TRUE(fs::exists(out / "variants_sweep.yaml"));
  fs::remove_all(out);
}

TEST(GeometryVariants, CliBadKeyNamesFileAndLine) {
  if (!haveGeometryCommand()) GTEST_SKIP() << "mrknee has no geometry subcommand yet";
  const fs::path f = fs::temp_directory_path() / ("mrknee_test_geometry_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(f) << "variants:\n  - {name: a, linkage.l_cb_mm: 45}\n  - {name: b, linkage.l_bc_mm: 45}\n";
  const ProgramRun r = runProgram("geometry " + f.string() + " --out " + f.string() + ".out");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(f.string() + ":3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("linkage.l_bc_mm"), std::string::npos) << r.output;
  fs::remove(f);
}

// The geometry comparison brakes with the scenario's damper: its law
// (damper.model) and its force scale. Before issue 24 it used the sigmoid's
// parameters whatever the model, so {damper.model: bingham} and
// {damper.force_scale: 3} both reported the seed's 2.90 / 7.68 N m.
TEST(GeometryVariants, BrakingTorqueFollowsTheDamperModelAndForceScale) {
  const biomech::Scenario seed;
  const geometry::VariantReport base = api::compareGeometry(seed).reports.at(0);
  // The seed's figures, as `mrknee geometry` prints them (README "Geometry").
  EXPECT_NEAR(base.max_braking0_nm, 2.90, 0.005);
  EXPECT_NEAR(base.max_braking_imax_nm, 7.68, 0.005);

  biomech::Scenario bingham = seed;
  bingham.damper.model = actuators::DamperModel::Bingham;
  const geometry::VariantReport b = api::compareGeometry(bingham).reports.at(0);
  EXPECT_GT(std::abs(b.max_braking_imax_nm - base.max_braking_imax_nm), 0.05) << b.max_braking_imax_nm;
  // Point by point, the library API's force of the same law at the same motion.
  ASSERT_FALSE(b.cycle.empty());
  for (const auto& c : b.cycle) {
    const double x_mm = (c.length_m - bingham.damper.ref_length_m) * 1e3, v_mm_s = c.rate_m_s * 1e3;
    const double f = api::damperForces(bingham, {bingham.damper.i_max_a}, {x_mm}, {v_mm_s}).at(0);
    const double sense = c.knee_rate_rad_s >= 0 ? 1.0 : -1.0;
    EXPECT_NEAR(c.braking_imax_nm, sense * f * c.moment_arm_m, 1e-9) << c.gait_pct;
  }

  // Every force parameter times 3, so every braking torque times 3.
  biomech::Scenario strong = seed;
  strong.damper_force_scale = 3;
  const geometry::VariantReport s3 = api::compareGeometry(strong).reports.at(0);
  EXPECT_NEAR(s3.max_braking0_nm, 3 * base.max_braking0_nm, 1e-9);
  EXPECT_NEAR(s3.max_braking_imax_nm, 3 * base.max_braking_imax_nm, 1e-9);

  // Bouc-Wen has memory: no torque at a point of the gait, a clear error instead.
  biomech::Scenario bw = seed;
  bw.damper.model = actuators::DamperModel::BoucWen;
  try {
    api::compareGeometry(bw);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key damper.model: bouc-wen has memory"), std::string::npos) << e.what();
  }
}
