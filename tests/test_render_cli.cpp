// `mrknee render` end to end: a saved run drawn again (a frame, a strobe, a
// PNG sequence, a video), a scenario simulated then drawn, and bad input
// (a missing run directory, an unreadable mesh, a bad percent) refused with
// exit status 2 and a message naming the file or key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "biomech/biomech.h"
#include "cli/render_command.h"
#include "render/picture.h"
#include "render/scene.h"
#include "program_run.h"
#include "viz/viz.h"

namespace fs = std::filesystem;

namespace {

using mrknee::testing::runProgram;

fs::path tempPath(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mrknee_render_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Width and height from a PNG file's IHDR chunk.
std::pair<unsigned, unsigned> pngSize(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  auto be32 = [&](int at) { return (unsigned(h[at]) << 24) | (unsigned(h[at + 1]) << 16) | (unsigned(h[at + 2]) << 8) | h[at + 3]; };
  return {be32(16), be32(20)};
}

// One short recorded run (one cycle of the default bench) for every test here.
class RenderCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new fs::path(tempPath("run"));
    const auto r = runProgram("simulate --quiet --set sim.cycles=1 --out " + run_->string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*run_);
    delete run_;
  }
  static fs::path* run_;
};
fs::path* RenderCli::run_ = nullptr;

TEST_F(RenderCli, AFrameAtAGaitPercentFromASavedRun) {
  const fs::path out = tempPath("frame.png");
  const auto r = runProgram("render --run " + run_->string() + " --at-percent 72 --width 320 --height 240 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("72.0 % of the cycle"), std::string::npos) << r.output;
  EXPECT_EQ(pngSize(out), std::make_pair(320u, 240u));
  fs::remove(out);
}

TEST_F(RenderCli, AStrobeOfTheSwing) {
  const fs::path out = tempPath("strobe.png");
  const auto r = runProgram("render --run " + run_->string() + " --strobe 6 --width 400 --height 300 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(pngSize(out), std::make_pair(400u, 300u));
  fs::remove(out);
}

TEST_F(RenderCli, AFrameSequenceHasOneFilePerFrame) {
  const fs::path dir = tempPath("frames");
  // 60 to 70 % of a 1 s cycle at 20 fps: 0.1 s, frames at 0, 0.05, 0.1 s.
  const auto r = runProgram("render --run " + run_->string() + " --frames " + dir.string() +
                            " --fps 20 --from-percent 60 --to-percent 70 --width 160 --height 120 --no-overlay");
  ASSERT_EQ(r.status, 0) << r.output;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".png";
  EXPECT_EQ(n, 3);
  EXPECT_EQ(pngSize(dir / "frame_00002.png"), std::make_pair(160u, 120u));
  fs::remove_all(dir);
}

TEST_F(RenderCli, AVideoHasTheExpectedFrameCountAndSize) {
  const std::string ffprobe = mrknee::viz::findProgram("ffprobe");
  if (ffprobe.empty() || mrknee::viz::findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path out = tempPath("swing.mp4");
  // The swing, 60 to 100 % of 1 s, at 25 fps: 0.4 s, 11 frames.
  const auto r = runProgram("render --run " + run_->string() + " --video " + out.string() +
                            " --fps 25 --from-percent 60 --width 320 --height 180");
  ASSERT_EQ(r.status, 0) << r.output;
  FILE* p = popen((ffprobe + " -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height "
                             "-of csv=p=0 " + out.string()).c_str(), "r");
  char buf[128] = "";
  const size_t n = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, n), "320,180,11\n");
  fs::remove(out);
}

TEST_F(RenderCli, CameraOptions) {
  const fs::path out = tempPath("camera.png");
  const auto r = runProgram("render --run " + run_->string() + " --camera front --perspective --fov 40 --distance 3 "
                            "--target 0,-0.5,0 --background 202020 --no-overlay --no-ghost --width 128 --height 96 --out " +
                            out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(pngSize(out), std::make_pair(128u, 96u));
  fs::remove(out);
}

TEST_F(RenderCli, AVideoWithoutFfmpegIsAClearError) {
  const fs::path out = tempPath("no-ffmpeg.mp4");
  const std::string cmd = "/usr/bin/env PATH=/nonexistent " + std::string(MRKNEE_BINARY) + " render --run " +
                          run_->string() + " --video " + out.string() + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[1024] = "";
  const size_t n = fread(buf, 1, sizeof buf - 1, p);
  const int status = pclose(p);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(std::string(buf, n).find("ffmpeg program is not on the PATH"), std::string::npos) << buf;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(RenderCli, ARenderKeyMayChangeHowARunIsDrawnButNotItsPhysics) {
  const fs::path out = tempPath("colour.png");
  auto r = runProgram("render --run " + run_->string() + " --set render.shell.color=00ff00 --width 64 --height 64 --out " +
                      out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  r = runProgram("render --run " + run_->string() + " --set controller.rate_hz=200 --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("render.* keys only"), std::string::npos) << r.output;
  fs::remove(out);
}

TEST_F(RenderCli, BadInputExitsTwoNamingTheFileOrKey) {
  auto r = runProgram("render --run /nonexistent/run-dir");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/nonexistent/run-dir"), std::string::npos) << r.output;

  r = runProgram("render --run " + run_->string() + " --set render.foot.file=/nonexistent/foot.stl --out /tmp/x.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("render.foot.file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/foot.stl"), std::string::npos) << r.output;

  r = runProgram("render --run " + run_->string() + " --at-percent 150");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--at-percent"), std::string::npos) << r.output;

  // An unreadable mesh named in a scenario file: its line.
  const fs::path yaml = tempPath("bad-mesh.yaml");
  std::ofstream(yaml) << "name: bad-mesh\nrender:\n  pylon:\n    file: /nonexistent/pylon.ply\n";
  r = runProgram("render " + yaml.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(yaml.string() + ":4: key render.pylon.file"), std::string::npos) << r.output;
  fs::remove(yaml);

  r = runProgram("render --run " + run_->string() + " --at-time 99");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("not in the recording"), std::string::npos) << r.output;
}

TEST(RenderCliScenario, AScenarioIsSimulatedThenDrawn) {
  const fs::path out = tempPath("scenario.png"), again = tempPath("again.png");
  const std::string name = "render_test_" + std::to_string(::getpid());
  const std::string size = " --at-percent 30 --width 96 --height 64 --out ";
  const auto r = runProgram("render --set sim.cycles=1 --set name=" + name + size + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(pngSize(out), std::make_pair(96u, 64u));
  // The simulated run is kept (runs/<name>, as simulate keeps it), and drawing
  // it again from there gives the same picture.
  const fs::path kept = fs::path("runs") / name;
  ASSERT_TRUE(fs::exists(kept / "timeseries.csv")) << r.output;
  const auto redraw = runProgram("render --run " + kept.string() + size + again.string());
  ASSERT_EQ(redraw.status, 0) << redraw.output;
  EXPECT_EQ(mrknee::testing::slurp(again), mrknee::testing::slurp(out));
  fs::remove(out);
  fs::remove(again);
  fs::remove_all(kept);
}

TEST(RenderCliScenario, ASwingReplayIsDrawnWithTheSimulationsHipPath) {
  mrknee::biomech::Scenario s;
  s.mode = mrknee::biomech::Mode::Swing;
  s = mrknee::biomech::resolveDefaults(s);
  const mrknee::biomech::KneeModel model(s);
  std::vector<mrknee::viz::Pose> poses(3);
  for (int k = 0; k < 3; ++k) poses[k].time_s = 0.6 + 0.2 * k;
  mrknee::render::placeHip(s, poses);
  for (const auto& p : poses) {
    const auto h = model.hipPath(p.time_s);
    EXPECT_DOUBLE_EQ(p.hip_m.x(), h.x);
    EXPECT_DOUBLE_EQ(p.hip_m.y(), h.y);
  }
  EXPECT_GT(poses[2].hip_m.x() - poses[0].hip_m.x(), 0.3);  // it walks
  EXPECT_FALSE(mrknee::render::sceneOf(s).terrain.empty());
}

}  // namespace
