// Issue 25, items 2 and 3: walking as a first-class mode. A walk is named after
// its mode (summary, plots, runs/<name>) while the bench keeps the seed's name;
// the seed's checkpoints say where they come from; `compare --set mode=walk`
// shows and writes the walking figures, overlays the ground reaction and names
// the mode; a law without a torque demand has no torque TV ("-", not 0.0).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "biomech/scenario.h"
#include "io/plot.h"
#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::testing::ProgramRun;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;
using namespace mrknee;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mrknee_walkfirst_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The cells of a CSV line.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// compare.csv as header and rows by controller.
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> rows;
  std::string at(const std::string& controller, const std::string& column) const {
    const auto c = std::find(header.begin(), header.end(), column);
    if (c == header.end()) return "<no column " + column + ">";
    const auto& r = rows.at(controller);
    const size_t i = static_cast<size_t>(c - header.begin());
    return i < r.size() ? r[i] : "";
  }
};
Csv readCsv(const fs::path& p) {
  std::stringstream in(slurp(p));
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.header = cells(line);
  while (std::getline(in, line)) {
    const auto c = cells(line);
    csv.rows[c.at(0)] = c;
  }
  return csv;
}

// The program in a working directory of its own (the default runs/<name> is relative to it).
struct InDirectory {
  fs::path before = fs::current_path();
  explicit InDirectory(const fs::path& d) {
    fs::create_directories(d);
    fs::current_path(d);
  }
  ~InDirectory() { fs::current_path(before); }
};

}  // namespace

TEST(WalkFirstClass, AWalkIsNamedAfterItsModeAndTheBenchKeepsTheSeedsName) {
  biomech::Scenario bench;
  EXPECT_EQ(biomech::resolveDefaults(bench).name, "seed-bench");
  biomech::Scenario walk;
  walk.mode = biomech::Mode::Walk;
  EXPECT_EQ(biomech::resolveDefaults(walk).name, "walk");
  walk.mode = biomech::Mode::Swing;
  EXPECT_EQ(biomech::resolveDefaults(walk).name, "swing");
  walk.name = "mine";
  EXPECT_EQ(biomech::resolveDefaults(walk).name, "mine") << "a name the user gave stays";
}

TEST(WalkFirstClass, AWalksSummaryDirectoryAndPlotsCarryItsName) {
  const fs::path d = tempDir("name");
  ::setenv("MRKNEE_NO_PLOTS", "0", 1);  // ctest turns the plots off (tests/CMakeLists.txt)
  ProgramRun r;
  {
    InDirectory in(d);
    r = runProgram("simulate --set mode=walk --set sim.cycles=2 --set sim.eval_cycles=1");
  }
  ::setenv("MRKNEE_NO_PLOTS", "1", 1);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("walk | ", 0), 0u) << r.output.substr(0, 200);
  EXPECT_FALSE(has(r.output, "seed-bench")) << r.output;
  EXPECT_TRUE(fs::exists(d / "runs/walk/metrics.json"));
  EXPECT_FALSE(fs::exists(d / "runs/seed-bench"));
  EXPECT_TRUE(has(slurp(d / "runs/walk/scenario.yaml"), "name: walk"));
  if (io::gnuplotAvailable()) {
    const std::string gp = slurp(d / "runs/walk/plots/run_plots.gp");
    EXPECT_TRUE(has(gp, "walk (walk mode, sosmc controller)")) << "the plots' subtitles";
    EXPECT_FALSE(has(gp, "seed-bench"));
    // The checkpoints are a person's walk on the worn prosthesis (README), not a bench's.
    EXPECT_FALSE(has(gp, "seed bench"));
    EXPECT_TRUE(has(gp, "Zuo et al. 2021, Fig. 21, a person walking on the worn prosthesis"));
  }
  fs::remove_all(d);
}

TEST(WalkFirstClass, CompareOfWalksShowsAndWritesTheWalkingFigures) {
  const fs::path d = tempDir("compare");
  ::setenv("MRKNEE_NO_PLOTS", "0", 1);
  const auto r = runProgram("compare --set mode=walk --set sim.cycles=3 --set sim.eval_cycles=2 --controllers constant,fsm "
                            "--jobs 2 --out " + d.string());
  ::setenv("MRKNEE_NO_PLOTS", "1", 1);
  ASSERT_EQ(r.status, 0) << r.output;
  // The mode named, the walking columns instead of the bench's checkpoints.
  EXPECT_TRUE(has(r.output, "walk (walk mode): the last 2 of 3 strides evaluated")) << r.output;
  EXPECT_TRUE(has(r.output, "trips / buckling / falls")) << r.output;
  EXPECT_TRUE(has(r.output, "vertical GRF (BW)")) << r.output;
  EXPECT_FALSE(has(r.output, "@14%")) << r.output;
  EXPECT_TRUE(has(r.output, "healthy")) << r.output;
  const Csv csv = readCsv(d / "compare.csv");
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.at("fsm", "mode"), "walk");
  // Each walking figure is the run's metrics.json's, to compare.csv's 6 digits.
  for (const char* who : {"constant", "fsm"}) {
    const auto m = nlohmann::json::parse(slurp(d / who / "metrics.json"));
    for (const char* k : {"falls", "trips", "buckling_events", "grf_vertical_peak_bw", "grf_vertical_max_bw",
                          "heel_strike_impact_bw", "stance_peak_flexion_deg", "min_toe_clearance_mm", "foot_slip_mm",
                          "stride_time_sd_pct", "stride_swing_rms_error_sd_deg"}) {
      const std::string cell = csv.at(who, k);
      ASSERT_FALSE(cell.empty() || cell[0] == '<') << who << " " << k << ": " << cell;
      const double want = m.at(k).get<double>();
      EXPECT_NEAR(std::stod(cell), want, 5e-6 * std::max(1.0, std::abs(want))) << who << " " << k;
    }
  }
  if (io::gnuplotAvailable()) {
    const std::string svg = slurp(d / "plots/ground_reaction.svg");
    EXPECT_TRUE(has(svg, ">fsm<")) << "one line per controller";
    EXPECT_TRUE(has(svg, ">constant<"));
    EXPECT_TRUE(has(svg, "body weights"));
    EXPECT_TRUE(has(svg, "mean of the 2 evaluated strides (of 3) per controller"));
  }
  fs::remove_all(d);
}

// fsm and constant want no torque: the README's "-", compare.csv's empty cell.
TEST(WalkFirstClass, ALawWithoutATorqueDemandHasNoTorqueTv) {
  const fs::path d = tempDir("tvtau");
  const auto r = runProgram("compare --set sim.cycles=1 --controllers fsm,pd --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "seed-bench (bench mode): the last 1 of 1 cycles evaluated")) << r.output;
  std::stringstream out(r.output);
  for (std::string line; std::getline(out, line);) {
    if (line.rfind("fsm ", 0) == 0) EXPECT_EQ(line.substr(line.size() - 2), " -") << line;
    if (line.rfind("pd ", 0) == 0) EXPECT_NE(line.back(), '-') << line;
  }
  const Csv csv = readCsv(d / "compare.csv");
  EXPECT_EQ(csv.at("fsm", "desired_torque_tv_per_cycle_Nm"), "");
  EXPECT_GT(std::stod(csv.at("pd", "desired_torque_tv_per_cycle_Nm")), 0.0);
  EXPECT_EQ(csv.at("pd", "mode"), "bench");
  fs::remove_all(d);
}
