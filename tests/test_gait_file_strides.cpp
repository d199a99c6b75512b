// Issue 25, item 6: a recording of several strides is not one stride. The
// loader finds the stride from the knee's periodicity (gaits/gait_file.cpp,
// repeatOf) and refuses the file naming it; one stride is still accepted.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "gaits/gaits.h"
#include "program_run.h"

namespace g = mrknee::gaits;
namespace fs = std::filesystem;
using mrknee::testing::runProgram;

namespace {

// The stride of the clean synthetic file (camargo2021-normal's, s).
constexpr double kStrideS = 1.147;

fs::path scratch() {
  const fs::path d = mrknee::testing::scratchPath("gait-strides");
  fs::create_directories(d);
  return d;
}

// `strides` strides of the built-in default gait at 100 Hz, as OpenSim's .mot
// (gait2392 signs: knee_angle = -flexion), from a heel strike to just before
// the next one after the last stride (as simulate's motion.mot ends).
fs::path writeStrides(const std::string& name, int strides, double stride_s = kStrideS) {
  const g::GaitCurves& c = g::builtinGait();
  const int n = static_cast<int>(std::lround(strides * stride_s * 100));
  std::string s = "synthetic\nversion=1\nnRows=" + std::to_string(n) + "\nnColumns=3\ninDegrees=yes\nendheader\n"
                  "time\thip_flexion_r\tknee_angle_r\n";
  for (int i = 0; i < n; ++i) {
    const double t = i / 100.0, p = std::fmod(t / stride_s, 1.0);
    char row[128];
    std::snprintf(row, sizeof row, "%.6f\t%.6f\t%.6f\n", t, c.thigh_deg.value(p), -c.knee_deg.value(p));
    s += row;
  }
  const fs::path p = scratch() / name;
  std::ofstream(p) << s;
  return p;
}

std::string refusal(const fs::path& p) {
  try {
    g::loadGaitFile(p.string());
  } catch (const g::GaitFileError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The stride the message names ("repeats every X s"), NaN without one.
double strideFound(const std::string& msg) {
  const size_t at = msg.find("repeats every ");
  return at == std::string::npos ? NAN : std::stod(msg.substr(at + 14));
}

}  // namespace

// The issue's file: 12 clean strides of 1.147 s. Main said "repeats every 6.88 s,
// about 2 strides" (it tried only span / k for k = 2..10, and 12 strides repeat
// after half the span too).
TEST(GaitFileStrides, TwelveStridesAreFoundAsTwelveOfTheirOwnLength) {
  const fs::path p = writeStrides("twelve.mot", 12);
  const std::string msg = refusal(p);
  ASSERT_FALSE(msg.empty()) << "a 12-stride file was accepted as one stride";
  EXPECT_TRUE(has(msg, p.string())) << msg;
  EXPECT_TRUE(has(msg, "12 strides")) << msg;
  EXPECT_TRUE(has(msg, "repeats every 1.147 s")) << msg;  // 4 digits: the refinement is within 0.5 ms here
}

// Any count (main found none for 11 and 13, whose stride is no span / k for k
// up to 10), and another stride. Within 1 ms: a tenth of the files' 10 ms sampling.
TEST(GaitFileStrides, EveryCountFromTwoToThirteen) {
  for (int k = 2; k <= 13; ++k) {
    const std::string msg = refusal(writeStrides("k" + std::to_string(k) + ".mot", k));
    EXPECT_TRUE(has(msg, std::to_string(k) + " strides of ")) << k << ": " << msg;
    EXPECT_NEAR(strideFound(msg), kStrideS, 1e-3) << k << ": " << msg;
  }
  const std::string msg = refusal(writeStrides("short.mot", 7, 0.93));
  EXPECT_TRUE(has(msg, "7 strides of ")) << msg;
  EXPECT_NEAR(strideFound(msg), 0.93, 1e-3) << msg;
}

// One stride is a gait file, its stride the span.
TEST(GaitFileStrides, OneStrideIsAccepted) {
  const g::GaitCurves c = g::loadGaitFile(writeStrides("one.mot", 1).string());
  EXPECT_NEAR(c.stride_time_s, 1.14, 1e-9);  // first to last sample: 115 samples at 100 Hz
}

// The real case: a walk's motion.mot (several strides of the person's
// gait clock) was run by `simulate --set gait.file=` and shown by `gait show`
// as one stride of the whole span.
TEST(GaitFileStrides, AWalksMotionFileIsRefusedByGaitShowAndSimulate) {
  const fs::path d = scratch() / "walk";
  fs::remove_all(d);
  ASSERT_EQ(runProgram("simulate --quiet --set mode=walk --set sim.cycles=5 --set sim.eval_cycles=2 --out " +
                       (d / "run").string())
                .status,
            0);
  const std::string mot = (d / "run" / "motion.mot").string();
  const auto show = runProgram("gait show " + mot);
  EXPECT_EQ(show.status, 2) << show.output;
  EXPECT_TRUE(has(show.output, "5 strides")) << show.output;
  const auto sim = runProgram("simulate --quiet --set gait.file=" + mot + " --out " + (d / "out").string());
  EXPECT_EQ(sim.status, 2) << sim.output;
  EXPECT_TRUE(has(sim.output, "key gait.file")) << sim.output;
  EXPECT_TRUE(has(sim.output, "5 strides")) << sim.output;
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove_all(d);
}
