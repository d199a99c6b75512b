// Issue 13: the defects a new user reproduced, one test each, through the program
// as the user ran it (exit status, message, and that nothing was half-written).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/render_command.h"
#include "render/picture.h"
#include "render/scene.h"
#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;

namespace {
// A fresh directory of its own per test, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("mrknee_defects_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

// 1. A run name is a directory under runs/: no separators, no "..".
TEST(UserDefects, RunNameCannotEscapeTheRunsFolder) {
  TempDir d("name");
  for (const char* name : {"../../escape", "/tmp/x/abs", "a/b", ".."}) {
    const auto r = runProgram("simulate --quiet --set name=" + std::string(name) + " --out " + (d / "out"));
    EXPECT_EQ(r.status, 2) << name << ": " << r.output;
    EXPECT_TRUE(has(r.output, "key name")) << r.output;
  }
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// 3. YAML requires unique keys: a repeated section is an error naming both lines.
TEST(UserDefects, DuplicateKeyIsAnErrorWithBothLines) {
  TempDir d("dup");
  write(d / "dup.yaml", "sim:\n  cycles: 3\nsim:\n  cycles: 2\n");
  const auto r = runProgram("simulate " + (d / "dup.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "dup.yaml:3: key sim")) << r.output;
  EXPECT_TRUE(has(r.output, "line 1")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// 4. A directory given as a gait file: exit 2 naming the key, not an I/O error.
TEST(UserDefects, GaitFileThatIsADirectoryIsBadInput) {
  TempDir d("gaitdir");
  const auto r = runProgram("simulate --quiet --set gait.file=" + d.path.string() + " --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "key gait.file")) << r.output;
  EXPECT_TRUE(has(r.output, "directory")) << r.output;
  EXPECT_FALSE(has(r.output, "underflow")) << r.output;
}

// 11. simulate's motion.mot holds sim.cycles strides: it is not one stride.
TEST(UserDefects, MultiStrideMotionFileIsRefusedWithHowToGiveOne) {
  TempDir d("multistride");
  ASSERT_EQ(runProgram("simulate --quiet --out " + (d / "run")).status, 0);
  const auto r = runProgram("simulate --quiet --set gait.file=" + (d / "run/motion.mot") + " --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "key gait.file")) << r.output;
  EXPECT_TRUE(has(r.output, "3 strides")) << r.output;
  EXPECT_TRUE(has(r.output, "one stride")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// 14. A known section given a scalar is not an unknown key.
TEST(UserDefects, SectionGivenAScalarSaysSo) {
  TempDir d("section");
  write(d / "s.yaml", "sim: 5\n");
  const auto r = runProgram("simulate " + (d / "s.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "s.yaml:1: key sim: is a section")) << r.output;
  EXPECT_FALSE(has(r.output, "unknown key")) << r.output;
}

// 15. An empty scenario file runs the defaults, but says so.
TEST(UserDefects, EmptyScenarioFileWarns) {
  TempDir d("empty");
  write(d / "e.yaml", "");
  const auto r = runProgram("simulate " + (d / "e.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "warning")) << r.output;
  EXPECT_TRUE(has(r.output, "empty")) << r.output;
}

// 8. `merge sl/*` after a first merge also matches sl/results.csv: skipped, with a warning.
TEST(UserDefects, MergeSkipsFilesAmongTheShardDirectories) {
  TempDir d("merge");
  write(d / "s.yaml", "set: {sim.cycles: 1, sim.eval_cycles: 1}\nlist: [{controller.rate_hz: 500}, {controller.rate_hz: 1000}]\n");
  for (const char* k : {"1", "2"})
    ASSERT_EQ(runProgram("sweep " + (d / "s.yaml") + " --quiet --no-plots --jobs 1 --shard " + k + "/2 --out " +
                         (d / "sl/shard") + k).status, 0);
  ASSERT_EQ(runProgram("merge --quiet " + (d / "sl/shard1") + " " + (d / "sl/shard2")).status, 0);
  const auto r = runProgram("merge " + (d / "sl/shard1") + " " + (d / "sl/shard2") + " " + (d / "sl/results.csv"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "warning")) << r.output;
  EXPECT_TRUE(has(r.output, "results.csv")) << r.output;
}

// 9. A sweep's table says what simulate says: stroke-limit events, and the status shows them.
TEST(UserDefects, SweepResultsCarryStrokeLimitsAndTripsInColumnsAndStatus) {
  TempDir d("strokesweep");
  write(d / "s.yaml", "list: [{linkage.l_cb_mm: 60}]\n");
  const auto r = runProgram("sweep " + (d / "s.yaml") + " --quiet --no-plots --jobs 1 --out " + (d / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  const std::string csv = slurp(d.path / "out/results.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_TRUE(has(header, ",trips,")) << header;  // with the walking figures (empty on the bench)
  EXPECT_TRUE(has(header, ",stroke_limit_events,status,")) << header;
  // simulate --set linkage.l_cb_mm=60 reports 4 stroke-limit events.
  EXPECT_TRUE(has(csv, ",4,stroke-limit,")) << csv;
}

// 10. A finished sweep directory is not rerun over without --resume or --force.
TEST(UserDefects, SweepIntoAFinishedDirectoryIsRefused) {
  TempDir d("sweepagain");
  write(d / "s.yaml", "set: {sim.cycles: 1, sim.eval_cycles: 1}\nlist: [{controller.rate_hz: 500}]\n");
  const std::string cmd = "sweep " + (d / "s.yaml") + " --quiet --no-plots --jobs 1 --out " + (d / "out");
  ASSERT_EQ(runProgram(cmd).status, 0);
  const auto before = fs::last_write_time(d.path / "out/results.csv");
  const auto again = runProgram(cmd);
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_TRUE(has(again.output, "--force")) << again.output;
  EXPECT_EQ(fs::last_write_time(d.path / "out/results.csv"), before);
  EXPECT_EQ(runProgram(cmd + " --resume").status, 0);
  EXPECT_EQ(runProgram(cmd + " --force").status, 0);
}

// 16. A semicolon-separated damper file: the error says the delimiter is the problem.
TEST(UserDefects, SemicolonDamperCsvGetsADelimiterHint) {
  TempDir d("semicolon");
  std::string csv = "time_s;displacement_mm;current_A;force_N\n";
  for (int i = 0; i < 20; ++i) csv += std::to_string(i * 0.01) + ";" + std::to_string(i) + ";1;" + std::to_string(10 * i) + "\n";
  write(d / "d.csv", csv);
  const auto r = runProgram("damper identify " + (d / "d.csv") + " --model bingham --out " + (d / "id.yaml"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "d.csv:1")) << r.output;
  EXPECT_TRUE(has(r.output, "';'")) << r.output;
  EXPECT_TRUE(has(r.output, "comma")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "id.yaml"));
}

// 5. The summary's reference line is the gait the run followed.
TEST(UserDefects, SummaryNamesTheReferenceGaitActuallyUsed) {
  TempDir d("refgait");
  const auto r = runProgram("simulate --set gait.source=schwartz2008-fast --out " + (d / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "reference gait: schwartz2008-fast 61.1 @ 72 %")) << r.output;
  EXPECT_FALSE(has(r.output, "Camargo 66.0")) << r.output;
}

// 12. A run that stopped early: the message says what the recording has.
TEST(UserDefects, RenderOfAShortRunSaysWhatTheRecordingHas) {
  TempDir d("shortrun");
  ASSERT_EQ(runProgram("simulate --quiet --out " + (d / "run")).status, 0);
  // What a run failing at 0.5 s leaves: the time series up to there.
  const std::string csv = slurp(d.path / "run/timeseries.csv");
  size_t end = 0;
  for (int line = 0; line < 501; ++line) end = csv.find('\n', end) + 1;
  write(d / "run/timeseries.csv", csv.substr(0, end));
  const auto r = runProgram("render --run " + (d / "run") + " --out " + (d / "f.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "cycle 3 is not in the recording")) << r.output;
  EXPECT_TRUE(has(r.output, "t = 0.000 to 0.500 s")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "f.png"));
}

// 13. A video's last frame at the end of a cycle is 100 % of it, not 0 % of the next.
TEST(UserDefects, LastFrameAtTheCycleEndIsLabelledOneHundredPercent) {
  std::vector<mrknee::viz::Pose> rec;
  for (int i = 0; i <= 3000; ++i) {  // 3 cycles of 1 s at 1 kHz; the sample at 3 s starts a fourth
    mrknee::viz::Pose p;
    p.time_s = i / 1000.0;
    p.gait_percent = (i % 1000) / 10.0;
    rec.push_back(p);
  }
  const auto shown = mrknee::render::sequencePoses(rec, 2.0, 3.0, 1.0 / 30);
  ASSERT_EQ(shown.size(), 31u);
  EXPECT_DOUBLE_EQ(shown.front().gait_percent, 0.0);
  EXPECT_NEAR(shown.back().time_s, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(shown.back().gait_percent, 100.0);
  // A cycle boundary inside a span of two strides stays the new cycle's 0 %.
  const auto two = mrknee::render::sequencePoses(rec, 1.0, 3.0, 0.5);
  EXPECT_DOUBLE_EQ(two[2].gait_percent, 0.0);
}

// 7. A gait-percent file written by `gait show --out` shows again, given its stride time.
TEST(UserDefects, GaitShowOfAPercentFileTakesTheCycleAsAnOption) {
  TempDir d("gaitshow");
  ASSERT_EQ(runProgram("gait show library --speed 1.4 --out " + (d / "g.csv")).status, 0);
  const auto bare = runProgram("gait show " + (d / "g.csv"));
  EXPECT_EQ(bare.status, 2) << bare.output;
  EXPECT_TRUE(has(bare.output, "--cycle")) << bare.output;
  EXPECT_FALSE(has(bare.output, "set gait.cycle_s")) << bare.output;
  const auto given = runProgram("gait show " + (d / "g.csv") + " --cycle 1.034");
  EXPECT_EQ(given.status, 0) << given.output;
  EXPECT_TRUE(has(given.output, "stride 1.034 s")) << given.output;
}

// 6. The six-sine refit of the seed's own six-sine gait converges (it starts from Table 2).
TEST(UserDefects, SixSineRefitOfTheSeedsGaitConverges) {
  const auto r = runProgram("gait sines zuo2021-table2");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(has(r.output, "did not converge")) << r.output;
  EXPECT_TRUE(has(r.output, "i,a1i,a2i,a3i,b1i,b2i,b3i")) << r.output;
}

// 2. An identified damper stays inside the keys' ranges (simulate runs it), and the
// values the fit cannot trust are warned about.
TEST(UserDefects, BoucWenIdentificationRespectsTheKeyRangesAndWarns) {
  TempDir d("identify");
  const auto fit = runProgram("damper identify " + std::string(MRKNEE_SOURCE_DIR) +
                              "/examples/damper/table4_synthetic.csv --model bouc-wen --quiet --out " + (d / "id.yaml"));
  ASSERT_EQ(fit.status, 0) << fit.output;
  EXPECT_TRUE(has(fit.output, "warning")) << fit.output;
  EXPECT_TRUE(has(fit.output, "x0_mm")) << fit.output;
  EXPECT_FALSE(has(slurp(d.path / "id.yaml"), "k1_n_per_mm: -")) << slurp(d.path / "id.yaml");
  const auto run = runProgram("simulate " + (d / "id.yaml") + " --quiet --out " + (d / "run"));
  EXPECT_EQ(run.status, 0) << run.output;
}

// 17. The physics the program implements is documented inside the repository.
TEST(UserDefects, ReadmePointsInsideTheRepositoryForTheModel) {
  const fs::path src(MRKNEE_SOURCE_DIR);
  const std::string readme = slurp(src / "README.md");
  EXPECT_FALSE(has(readme, "../shared")) << "README.md points outside the repository";
  EXPECT_TRUE(has(readme, "docs/MODEL.md"));
  const std::string model = slurp(src / "docs/MODEL.md");
  EXPECT_TRUE(has(model, "Zuo et al., Appl. Sci.")) << "docs/MODEL.md cites the seed";
  EXPECT_TRUE(has(model, "Spencer et al. (1997)"));
  EXPECT_FALSE(has(model, "../")) << "docs/MODEL.md points outside the repository";
  if (has(readme, "docs/GAIT_RIG.md")) {
    EXPECT_TRUE(fs::exists(src / "docs/GAIT_RIG.md"));
  }
}

// Asked for: a walking run's motion.mot moves the pelvis with the recorded hip, and
// loads.sto beside it holds the knee torque, the damper force and the ground reaction.
TEST(UserDefects, WalkingRunWritesPelvisTranslationAndLoadsSto) {
  TempDir d("walkmot");
  const auto r = runProgram("simulate --quiet --set mode=walk --out " + (d / "run"));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string mot = slurp(d.path / "run/motion.mot");
  EXPECT_TRUE(has(mot, "nColumns=5\ninDegrees=yes\nendheader\ntime\tpelvis_tx\tpelvis_ty\thip_flexion_r\tknee_angle_r\n"));
  const std::string sto = slurp(d.path / "run/loads.sto");
  EXPECT_TRUE(has(sto, "endheader\ntime\tknee_torque_Nm\tdamper_force_N\tpylon_load_N\tprosthesis_ground_force_vx\t"))
      << sto.substr(0, 300);
  EXPECT_EQ(std::count(sto.begin(), sto.end(), '\n'), std::count(mot.begin(), mot.end(), '\n'));
  for (const auto& e : fs::directory_iterator(d.path)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
}

// Asked for: the bench's metrics.json lists each evaluated cycle's errors; the last
// one's are the aggregate's when one cycle is evaluated.
TEST(UserDefects, BenchMetricsListEachEvaluatedCycle) {
  TempDir d("cycles");
  ASSERT_EQ(runProgram("simulate --quiet --set sim.eval_cycles=2 --out " + (d / "two")).status, 0);
  const auto two = nlohmann::json::parse(slurp(d.path / "two/metrics.json"));
  ASSERT_EQ(two["cycles"].size(), 2u) << two.dump(2);
  EXPECT_EQ(two["cycles"][0]["cycle"], 2);
  EXPECT_EQ(two["cycles"][1]["cycle"], 3);
  for (const char* k : {"rms_error_deg", "max_pos_error_deg", "max_neg_error_deg", "swing_rms_error_deg"})
    EXPECT_TRUE(two["cycles"][0].contains(k)) << k;
  // The default evaluates the last cycle alone: its entry is the aggregate.
  ASSERT_EQ(runProgram("simulate --quiet --out " + (d / "one")).status, 0);
  const auto one = nlohmann::json::parse(slurp(d.path / "one/metrics.json"));
  ASSERT_EQ(one["cycles"].size(), 1u);
  for (const char* k : {"rms_error_deg", "max_pos_error_deg", "max_neg_error_deg", "swing_rms_error_deg"})
    EXPECT_EQ(one["cycles"][0][k], one[k]) << k;
}
