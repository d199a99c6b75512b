// The pictures of a run, a comparison, a sweep and the geometry figures: each is
// written as a real PNG of its stated size (and an SVG), refreshed by a rerun, and
// never fails the run when gnuplot is missing or fails; the run's data files do
// not change because of them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "io/plot.h"
#include "io/run_plots.h"
#include "program_run.h"
#include "studies/sweeps/plots.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;
using namespace mrknee;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mrknee_plots_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

struct PngSize {
  unsigned width = 0, height = 0;
  bool ok = false;
};
// The PNG signature and the IHDR chunk (always the first): width and height, big-endian.
PngSize pngSize(const fs::path& p) {
  const std::string b = slurp(p);
  PngSize s;
  if (b.size() < 24 || b.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) != 0 || b.compare(12, 4, "IHDR") != 0) return s;
  auto be32 = [&](size_t at) {
    unsigned v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
    return v;
  };
  s.width = be32(16), s.height = be32(20), s.ok = true;
  return s;
}

void expectFigures(const fs::path& plots, const std::vector<io::PlotFigure>& figures) {
  for (const auto& f : figures) {
    const PngSize s = pngSize(plots / (f.name + ".png"));
    EXPECT_TRUE(s.ok) << f.name << ".png is not a PNG";
    EXPECT_EQ(s.width, static_cast<unsigned>(f.width)) << f.name;
    EXPECT_EQ(s.height, static_cast<unsigned>(f.height)) << f.name;
    EXPECT_NE(slurp(plots / (f.name + ".svg")).find("<svg"), std::string::npos) << f.name << ".svg";
  }
  for (const auto& e : fs::directory_iterator(plots)) EXPECT_NE(e.path().extension(), ".tmp") << "left behind: " << e.path();
}

// A short bench run: two cycles, both evaluated (the overlay has two thin lines and a mean).
const std::string kShort = "--set sim.cycles=2 --set sim.eval_cycles=2 --quiet";

#define REQUIRE_GNUPLOT() \
  if (!io::gnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed"

// ctest turns the run plots off for the other suites (tests/CMakeLists.txt); these want them.
const bool kPlotsOn = [] {
  ::unsetenv("MRKNEE_NO_PLOTS");
  return true;
}();

}  // namespace

TEST(RunPlots, SimulateWritesEachFigureAsAPngOfItsSizeAndAnSvg) {
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("simulate");
  const auto r = runProgram("simulate " + kShort + " --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  const auto figures = io::runPlotFigures(false);
  ASSERT_EQ(figures.size(), 4u);
  expectFigures(d / "plots", figures);
  EXPECT_FALSE(fs::exists(d / "plots/ground_reaction.png")) << "the bench has no ground";
  // Readable without the README: titles and axes in words with units.
  const std::string knee = slurp(d / "plots/knee_angle.svg"), error = slurp(d / "plots/knee_error.svg");
  EXPECT_NE(knee.find("Knee angle and its reference"), std::string::npos);
  EXPECT_NE(knee.find("knee flexion (deg)"), std::string::npos);
  EXPECT_NE(knee.find("each evaluated cycle (2)"), std::string::npos);
  EXPECT_NE(knee.find("mean of the 2 cycles"), std::string::npos);
  EXPECT_NE(error.find("Zuo et al. 2021, Fig. 21"), std::string::npos);
  EXPECT_NE(error.find("+9.4"), std::string::npos);
  EXPECT_NE(slurp(d / "plots/coil_current.svg").find("coil current (A)"), std::string::npos);
  const std::string damper = slurp(d / "plots/damper.svg");
  EXPECT_NE(damper.find("damper force (N)"), std::string::npos);
  EXPECT_NE(damper.find("damper length (mm)"), std::string::npos);
  // The script names its files relative to plots/ (the run directory was renamed into place).
  EXPECT_EQ(slurp(d / "plots/run_plots.gp").find(d.string()), std::string::npos);
  fs::remove_all(d);
}

TEST(RunPlots, ForcedRerunRefreshesEveryFigure) {
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("rerun");
  ASSERT_EQ(runProgram("simulate " + kShort + " --out " + d.string()).status, 0);
  const auto figures = io::runPlotFigures(false);
  std::map<std::string, std::string> before;
  std::map<std::string, fs::file_time_type> mtime;
  for (const auto& f : figures) {
    before[f.name] = slurp(d / "plots" / (f.name + ".png"));
    mtime[f.name] = fs::last_write_time(d / "plots" / (f.name + ".png"));
  }
  // Other data (another controller): every picture changes.
  const auto r = runProgram("simulate " + kShort + " --set controller.type=pd --force --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  expectFigures(d / "plots", figures);
  for (const auto& f : figures) {
    EXPECT_NE(slurp(d / "plots" / (f.name + ".png")), before[f.name]) << f.name << " was not redrawn";
    EXPECT_GE(fs::last_write_time(d / "plots" / (f.name + ".png")), mtime[f.name]) << f.name;
  }
  fs::remove_all(d);
}

TEST(RunPlots, WalkingAddsTheGroundReactionInBodyWeights) {
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("walk");
  const auto r = runProgram("simulate --set mode=walk --set sim.cycles=2 --set sim.eval_cycles=1 --quiet --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto figures = io::runPlotFigures(true);
  ASSERT_EQ(figures.back().name, "ground_reaction");
  expectFigures(d / "plots", figures);
  const std::string g = slurp(d / "plots/ground_reaction.svg");
  EXPECT_NE(g.find("body weights"), std::string::npos);
  EXPECT_NE(g.find("fore-aft"), std::string::npos);
  EXPECT_NE(g.find("toe clearance (mm)"), std::string::npos);
  fs::remove_all(d);
}

TEST(RunPlots, MissingOrFailingGnuplotIsAWarningNotAFailure) {
  const fs::path d = tempDir("nognuplot");
  const std::string bin = MRKNEE_BINARY;
  // No gnuplot on the PATH; a MRKNEE_GNUPLOT that does not exist; one that fails.
  const std::vector<std::string> envs{"PATH=/nonexistent", "MRKNEE_GNUPLOT=/nonexistent/gnuplot", "MRKNEE_GNUPLOT=false"};
  for (size_t i = 0; i < envs.size(); ++i) {
    const fs::path out = d / std::to_string(i);
    const std::string cmd = "env " + envs[i] + " " + bin + " simulate " + kShort + " --out " + out.string() + " 2>&1";
    std::string output;
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
    const int st = pclose(p);
    ASSERT_TRUE(WIFEXITED(st)) << envs[i];
    EXPECT_EQ(WEXITSTATUS(st), 0) << envs[i] << ": " << output;
    EXPECT_NE(output.find("warning"), std::string::npos) << envs[i] << ": " << output;
    EXPECT_NE(output.find("gnuplot"), std::string::npos) << envs[i] << ": " << output;
    EXPECT_TRUE(fs::exists(out / "timeseries.csv")) << envs[i];
    EXPECT_TRUE(fs::exists(out / "metrics.json")) << envs[i];
    EXPECT_FALSE(fs::exists(out / "plots/knee_angle.png")) << envs[i];
    EXPECT_FALSE(fs::exists(out / "plots/knee_angle.png.tmp")) << envs[i];
  }
  fs::remove_all(d);
}

TEST(RunPlots, AFailedRunKeepsItsExitStatusAndPlotsWhatItHas) {
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("failed");
  // tests/test_cli.cpp: the simulated knee exceeds a stroke limit that is an error, in the first cycle.
  const auto r = runProgram("simulate --set sim.cycles=1 --set controller.type=constant --set damper.length_max_mm=228 "
                            "--set damper.stroke_limit=error --out " + d.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  for (const char* f : {"coil_current.png", "damper.png"}) EXPECT_TRUE(pngSize(d / "plots" / f).ok) << f;
  fs::remove_all(d);
}

TEST(RunPlots, AWalkThatFallsEarlyPlotsItsRecordingAgainstTime) {
  // 12 cycles asked, the last 3 shown; a fall in the second stride (a 50 mm
  // obstacle at 1 m, README) must still draw the figures against time over what
  // was recorded, not over an empty window (gnuplot: "all points undefined").
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("fell");
  const auto r = runProgram("simulate --set mode=walk --set terrain.type=obstacle --out " + d.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  for (const char* f : {"coil_current.png", "damper.png", "ground_reaction.png"})
    EXPECT_TRUE(pngSize(d / "plots" / f).ok) << f;
  fs::remove_all(d);
}

TEST(RunPlots, DataFilesDoNotDependOnThePlots) {
  const fs::path d = tempDir("same");
  ASSERT_EQ(runProgram("simulate " + kShort + " --out " + (d / "with").string()).status, 0);
  const std::string bin = MRKNEE_BINARY;
  ASSERT_EQ(std::system(("MRKNEE_NO_PLOTS=1 " + bin + " simulate " + kShort + " --out " + (d / "without").string()).c_str()),
            0);
  EXPECT_FALSE(fs::exists(d / "without/plots"));
  EXPECT_EQ(slurp(d / "with/timeseries.csv"), slurp(d / "without/timeseries.csv"));
  EXPECT_EQ(slurp(d / "with/metrics.json"), slurp(d / "without/metrics.json"));
  EXPECT_EQ(slurp(d / "with/motion.mot"), slurp(d / "without/motion.mot"));
  fs::remove_all(d);
}

TEST(RunPlots, CompareOverlaysTheControllers) {
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("compare");
  const auto r = runProgram("compare --controllers pd,sosmc --set sim.cycles=1 --jobs 2 --quiet --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  expectFigures(d / "plots", io::comparePlotFigures());
  for (const char* f : {"knee_angle.svg", "knee_error.svg"}) {
    const std::string svg = slurp(d / "plots" / f);
    EXPECT_NE(svg.find(">pd<"), std::string::npos) << f;
    EXPECT_NE(svg.find(">sosmc<"), std::string::npos) << f;
  }
  EXPECT_NE(slurp(d / "plots/knee_error.svg").find("Zuo et al. 2021"), std::string::npos);
  fs::remove_all(d);
}

TEST(PlotPalette, DistinctAndDarkEnoughOnWhite) {
  const auto& p = io::plotPalette();
  EXPECT_GE(p.size(), 6u);
  EXPECT_EQ(std::set<std::string>(p.begin(), p.end()).size(), p.size());
  for (const auto& c : p) {
    ASSERT_EQ(c.size(), 7u) << c;
    // WCAG relative luminance; a pale yellow (#F0E442) has 0.75, contrast 1.3 on white.
    double lum = 0;
    const double w[3] = {0.2126, 0.7152, 0.0722};
    for (int i = 0; i < 3; ++i) {
      const double v = std::stoi(c.substr(1 + 2 * i, 2), nullptr, 16) / 255.0;
      lum += w[i] * (v <= 0.03928 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
    }
    EXPECT_GE(1.05 / (lum + 0.05), 2.0) << c << " is too pale on white";
  }
}

TEST(SweepPlots, AFailedConditionIsAGapInItsLineNotJoinedAcross) {
  // Walking sweeps fall at some speeds (README): a line must not join the
  // neighbours of a condition that has no value, as if it had one between them.
  REQUIRE_GNUPLOT();
  const auto& columns = sweeps::sweepMetricColumns();
  const std::vector<std::string> keys{"gait.speed_mps"};
  std::map<size_t, sweeps::ConditionRecord> rows;
  for (size_t id = 0; id < 3; ++id) {
    sweeps::ConditionRecord c;
    c.id = id, c.keys = keys;
    c.status = id == 1 ? "failed" : "ok";
    c.values = {biomech::KeyValue(1.0 + 0.2 * static_cast<double>(id))};
    if (id != 1) c.metrics.assign(columns.size(), std::optional<double>(5.0 + static_cast<double>(id)));
    rows[id] = c;
  }
  const fs::path d = tempDir("sweepgap");
  EXPECT_EQ(sweeps::writeSweepPlots(d.string(), keys, rows, "grid"), "");
  const std::string dat = slurp(d / "swing_rms_error_deg_vs_gait.speed_mps.dat");
  const size_t a = dat.find("1 5"), gap = dat.find("nan"), b = dat.find("1.4 7");
  ASSERT_NE(gap, std::string::npos) << dat;
  EXPECT_TRUE(a < gap && gap < b) << dat;
  EXPECT_NE(slurp(d / "swing_rms_error_deg_vs_gait.speed_mps.gp").find("1 without it"), std::string::npos);
  fs::remove_all(d);
}

TEST(SweepPlots, WordsPointsAndOnlyKeysThatVary) {
  REQUIRE_GNUPLOT();
  EXPECT_EQ(sweeps::keyInWords("controller.rate_hz"), "sample rate (Hz)");
  EXPECT_EQ(sweeps::metricInWords("rms_error_deg"), "RMS knee error over the cycle (deg)");
  const auto& columns = sweeps::sweepMetricColumns();
  const std::vector<std::string> keys{"nominal.shank_mass_factor", "controller.rate_hz"};
  std::map<size_t, sweeps::ConditionRecord> rows;
  for (size_t id = 0; id < 5; ++id) {
    sweeps::ConditionRecord c;
    c.id = id, c.status = "ok", c.keys = keys;
    c.values = {biomech::KeyValue(0.9 + 0.05 * static_cast<double>(id)), biomech::KeyValue(1000.0)};  // the rate does not vary
    c.metrics.assign(columns.size(), std::optional<double>(1.0 + static_cast<double>(id * id % 3)));
    rows[id] = c;
  }
  const fs::path d = tempDir("sweep");
  EXPECT_EQ(sweeps::writeSweepPlots(d.string(), keys, rows, "random"), "");
  const fs::path png = d / "rms_error_deg_vs_nominal.shank_mass_factor.png";
  const PngSize s = pngSize(png);
  EXPECT_TRUE(s.ok);
  EXPECT_EQ(s.width, 900u);
  EXPECT_EQ(s.height, 600u);
  EXPECT_FALSE(fs::exists(d / "rms_error_deg_vs_controller.rate_hz.png")) << "a key that does not vary";
  const std::string gp = slurp(d / "rms_error_deg_vs_nominal.shank_mass_factor.gp");
  EXPECT_NE(gp.find("with points"), std::string::npos) << "Monte Carlo draws are a scatter";
  EXPECT_EQ(gp.find("linespoints"), std::string::npos);
  EXPECT_NE(gp.find("set key inside"), std::string::npos);
  EXPECT_NE(gp.find("\"RMS knee error over the cycle (deg)\""), std::string::npos);
  EXPECT_NE(gp.find("\"nominal m2 / plant m2\""), std::string::npos);
  // A failing gnuplot is the sweep's warning, not an exception.
  ::setenv("MRKNEE_GNUPLOT", "false", 1);
  const std::string warning = sweeps::writeSweepPlots((d / "failing").string(), keys, rows, "random");
  ::unsetenv("MRKNEE_GNUPLOT");
  EXPECT_NE(warning.find("gnuplot failed"), std::string::npos) << warning;
  fs::remove_all(d);
}

TEST(GeometryPlots, BrakingTorqueColoursAreDistinctAndTheDipsExplained) {
  REQUIRE_GNUPLOT();
  const fs::path d = tempDir("geometry");
  const auto r = runProgram("geometry " + (fs::path(__FILE__).parent_path().parent_path() / "examples/geometry/variants.yaml").string() +
                            " --quiet --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const PngSize s = pngSize(d / "braking_torque.png");
  EXPECT_TRUE(s.ok);
  EXPECT_EQ(s.height, 680u);
  const std::string gp = slurp(d / "braking_torque.gp");
  EXPECT_NE(gp.find("Negative dips at the knee's velocity reversals"), std::string::npos);
  // No two curves drawn alike (colour and dash), and no colour outside the palette.
  std::set<std::string> styles;
  size_t curves = 0;
  const std::regex style("lt ([0-9]+) dt ([0-9]+)");
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), style); it != std::sregex_iterator(); ++it, ++curves) {
    styles.insert((*it)[0]);
    EXPECT_LE(std::stoul((*it)[1]), io::plotPalette().size());
  }
  EXPECT_GE(curves, 4u);
  EXPECT_EQ(styles.size() * 2, curves) << "the PNG and the SVG draw the same curves: each style twice";
  fs::remove_all(d);
}
