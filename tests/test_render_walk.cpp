// Pictures of whole-cycle walking (mode walk): the hip dot lands where the
// recorded hip projects, the ground reaction arrow is drawn only under load,
// from the foot, as long as its scale says; a strobe over strides spreads its
// poses along the path; a tracked sequence keeps the hip in place. Each check
// measures pixels of a known camera against the recorded numbers.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/units.h"
#include "biomech/biomech.h"
#include "io/scenario_yaml.h"
#include "program_run.h"
#include "viz/viz.h"

namespace {

namespace fs = std::filesystem;
using namespace mrknee::viz;
constexpr int kW = 640, kH = 480;

SceneDesc sceneWith(std::vector<Vec2> terrain = {}) {
  SceneDesc s;
  s.colors = defaultColors();
  s.terrain = std::move(terrain);
  return s;
}

// An orthographic side camera showing `half_height_m` above and below the target.
Camera sideCamera(const Vec2& target, double half_height_m) {
  Camera c;
  c.view = "side";
  c.orthographic = true;
  c.fov_deg = 30;
  c.distance_m = half_height_m / std::tan(15 * mrknee::kRadPerDeg);
  c.target_m = Vec3(target.x(), target.y(), 0);
  return c;
}

// That camera by hand: x to the right, y up, the target at the image centre.
Vec2 toPixel(const Vec2& p, const Vec2& target, double half_height_m, int w, int h) {
  const double px_per_m = (h / 2.0) / half_height_m;
  return {w / 2.0 + (p.x() - target.x()) * px_per_m, h / 2.0 - (p.y() - target.y()) * px_per_m};
}

const uint8_t* pixel(const Image& im, int x, int y) { return &im.rgba[(static_cast<size_t>(y) * im.width + x) * 4]; }

// The pixels a predicate picks: their count, centroid and bounding box.
struct Blob {
  double n = 0;
  Vec2 centroid{NAN, NAN};
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
template <class Pick>
Blob blobOf(const Image& im, Pick pick, int from_x = 0, int to_x = -1) {
  Blob b;
  Vec2 sum = Vec2::Zero();
  for (int y = 0; y < im.height; ++y)
    for (int x = from_x; x < (to_x < 0 ? im.width : to_x); ++x)
      if (pick(pixel(im, x, y))) {
        sum += Vec2(x + 0.5, y + 0.5);
        ++b.n;
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      }
  if (b.n > 0) b.centroid = sum / b.n;
  return b;
}
bool notBlack(const uint8_t* p) { return p[0] || p[1] || p[2]; }
// Hues of the markers' default colours under any shading: magenta (hip), orange (arrow).
bool magenta(const uint8_t* p) { return p[0] > 60 && p[2] > 60 && p[1] < 0.4 * std::min(p[0], p[2]) && std::abs(p[0] - p[2]) < 40; }
bool orange(const uint8_t* p) { return p[0] > 120 && p[1] > 0.35 * p[0] && p[1] < 0.75 * p[0] && p[2] < 0.2 * p[0]; }

Pose walkingPose(const Vec2& hip, double thigh, double knee, const Vec2& grf = Vec2::Zero()) {
  Pose p;
  p.walking = true;
  p.hip_m = hip;
  p.thigh_rad = p.knee_ref_rad = thigh;
  p.knee_rad = knee;
  p.grf_n = grf;
  return p;
}

DrawOptions markersOnly(double grf_m_per_n, double hip_dot_m) {
  DrawOptions o;
  o.background = {0, 0, 0};
  o.lit = false;
  o.only_part = -2;
  o.grf_m_per_n = grf_m_per_n;
  o.hip_marker_m = hip_dot_m;
  return o;
}

TEST(RenderWalk, TheHipDotIsWhereTheHipProjects) {
  const Vec2 target(0.05, -0.5);
  Renderer r(sceneWith(), kW, kH, 1);
  const double px_per_m = (kH / 2.0) / 0.6;
  for (const Vec2& hip : {Vec2(0, 0), Vec2(0.21, -0.13)}) {
    const Pose pose = walkingPose(hip, 15 * mrknee::kRadPerDeg, 40 * mrknee::kRadPerDeg);
    Image im;
    r.render(sideCamera(target, 0.6), {LegInstance{pose}}, markersOnly(0, 0.015), im);
    const Blob dot = blobOf(im, notBlack);
    const Vec2 want = toPixel(hip, target, 0.6, kW, kH);
    EXPECT_LT((dot.centroid - want).norm(), 1.0) << "dot at " << dot.centroid.transpose() << ", hip at " << want.transpose();
    EXPECT_NEAR(dot.n, M_PI * std::pow(0.015 * px_per_m, 2), 0.1 * M_PI * std::pow(0.015 * px_per_m, 2));
    // Over the whole leg, lit: the dot is seen over the thigh, at the hip.
    DrawOptions lit;
    lit.hip_marker_m = 0.015;
    r.render(sideCamera(target, 0.6), {LegInstance{pose}}, lit, im);
    EXPECT_LT((blobOf(im, magenta).centroid - want).norm(), 1.0);
  }
}

TEST(RenderWalk, TheGroundReactionArrowShowsOnlyUnderLoadAndGrowsWithIt) {
  // A straight leg standing with the hip at the origin: heel and toe spheres
  // (centres 0.95 m down, radius 20 mm) 2 mm into the ground at y = -0.968.
  const double ground = -0.968, m_per_n = 0.5 / 800;
  const Vec2 target(0.05, -0.5);
  Renderer r(sceneWith({Vec2(-1, ground), Vec2(2, ground)}), kW, kH, 1);
  const double px_per_m = (kH / 2.0) / 0.6;
  auto arrow = [&](const Vec2& grf) {
    Image im;
    r.render(sideCamera(target, 0.6), {LegInstance{walkingPose(Vec2::Zero(), 0, 0, grf)}}, markersOnly(m_per_n, 0), im);
    return blobOf(im, notBlack);
  };
  EXPECT_EQ(arrow(Vec2(0, 0)).n, 0);
  EXPECT_EQ(arrow(Vec2(5, 15)).n, 0);  // below the 20 N of contact onset
  const Vec2 base = toPixel(Vec2(0.055, ground), target, 0.6, kW, kH);  // midway between the spheres
  double last_length = 0;
  for (const double fy : {300.0, 600.0, 1000.0}) {
    const Blob a = arrow(Vec2(0, fy));
    const double length = a.y1 + 1 - a.y0;
    EXPECT_NEAR(length, fy * m_per_n * px_per_m, 2.0) << fy << " N";
    EXPECT_NEAR(a.y1 + 1, base.y(), 1.0) << "the arrow starts on the ground";
    EXPECT_NEAR(0.5 * (a.x0 + a.x1 + 1), base.x(), 1.0) << "under the foot's centre of pressure";
    EXPECT_GT(length, last_length + 50);
    last_length = length;
  }
  // Tilted: the tip leans forward by the horizontal part.
  const Blob tilted = arrow(Vec2(300, 600));
  EXPECT_NEAR(tilted.x1 + 1, base.x() + 300 * m_per_n * px_per_m, 3.0);
  EXPECT_NEAR(tilted.y0, base.y() - 600 * m_per_n * px_per_m, 3.0);

  // In the full picture: orange pixels above the foot with the load, none without.
  auto orangeAboveFoot = [&](double fy) {
    DrawOptions o;
    o.grf_m_per_n = m_per_n;
    Image im;
    r.render(sideCamera(target, 0.6), {LegInstance{walkingPose(Vec2::Zero(), 0, 0, Vec2(0, fy))}}, o, im);
    const Blob b = blobOf(im, orange);
    return b.n > 0 && b.y1 < base.y() + 1 ? b.n : 0.0;
  };
  EXPECT_EQ(orangeAboveFoot(0), 0);
  EXPECT_GT(orangeAboveFoot(800), 0.5 * 0.5 * px_per_m * 3);  // 0.5 m of a shaft at least 3 px wide
}

TEST(RenderWalk, TheCentreOfPressureIsUnderTheSphereThatBearsTheLoad) {
  const LegDims d;
  const std::vector<Vec2> level{Vec2(-5, 0), Vec2(5, 0)};
  // Standing straight, the hip 0.968 m up: both spheres 2 mm deep, the centre midway.
  const Pose flat = walkingPose(Vec2(1.0, 0.968), 0, 0);
  EXPECT_NEAR(pressureCentre(d, level, flat).x(), 1.0 + 0.055, 1e-9);
  EXPECT_NEAR(pressureCentre(d, level, flat).y(), 0.0, 1e-12);
  // Heel strike: the shank turned forward, the toe up: the heel bears it all.
  const Pose heel = walkingPose(Vec2(0, 0.955), 10 * mrknee::kRadPerDeg, 0);
  const LegPoints hp = legPoints(d, heel.hip_m, heel.thigh_rad, 0);
  const Vec2 heel_centre = hp.ankle + Eigen::Rotation2Dd(10 * mrknee::kRadPerDeg) * d.heel_m;
  EXPECT_NEAR(pressureCentre(d, level, heel).x(), heel_centre.x(), 1e-9);
  // Push-off: the shank back, the heel up: the toe.
  const Pose toe = walkingPose(Vec2(0, 0.93), -20 * mrknee::kRadPerDeg, 0);
  const LegPoints tp = legPoints(d, toe.hip_m, toe.thigh_rad, 0);
  EXPECT_NEAR(pressureCentre(d, level, toe).x(), (tp.ankle + Eigen::Rotation2Dd(-20 * mrknee::kRadPerDeg) * d.toe_m).x(), 1e-9);
  // On a step 0.1 m up the base is on the step's surface.
  const std::vector<Vec2> step{Vec2(-5, 0.1), Vec2(5, 0.1)};
  EXPECT_NEAR(pressureCentre(d, step, walkingPose(Vec2(1.0, 1.068), 0, 0)).y(), 0.1, 1e-12);
  EXPECT_NEAR(terrainHeight({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0.5)}, 1.5), 0.25, 1e-12);
}

TEST(RenderWalk, ATimeseriesWithTheWalkingColumnsGivesHipAndGroundReaction) {
  const fs::path csv = fs::temp_directory_path() / ("mrknee-walk-ts-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(csv) << "time_s,gait_percent,thigh_deg,knee_deg,knee_ref_deg,current_A,hip_x_m,hip_y_m,grf_x_N,grf_y_N\n"
                        "0.0,0,10,5,5,0,1.0,0.95,-50,700\n"
                        "0.1,10,12,6,6,0,1.2,0.97,50,900\n";
  const std::vector<Pose> poses = readTimeseries(csv.string());
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_TRUE(poses[0].walking);
  EXPECT_EQ(poses[1].hip_m, Vec2(1.2, 0.97));
  const Pose mid = poseAt(poses, 0.05);
  EXPECT_NEAR(mid.hip_m.x(), 1.1, 1e-12);
  EXPECT_NEAR(mid.grf_n.x(), 0.0, 1e-9);
  EXPECT_NEAR(mid.grf_n.y(), 800.0, 1e-9);
  std::ofstream(csv) << "time_s,gait_percent,thigh_deg,knee_deg,knee_ref_deg,current_A\n0.0,0,10,5,5,0\n";
  EXPECT_FALSE(readTimeseries(csv.string())[0].walking);
  fs::remove(csv);
}

// ---- The program on a short walking run --------------------------------------

using mrknee::testing::runProgram;

// The recorded columns read here by name, apart from viz::readTimeseries.
struct Sample {
  double time_s, gait_percent;
  Vec2 hip, grf;
};
std::vector<Sample> readSamples(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  auto column = [&](const char* name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const long t = column("time_s"), g = column("gait_percent"), hx = column("hip_x_m"), hy = column("hip_y_m"),
             fx = column("grf_x_N"), fy = column("grf_y_N");
  std::vector<Sample> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) f.push_back(line);
    auto num = [&](long k) { return std::stod(f.at(k)); };
    out.push_back({num(t), num(g), Vec2(num(hx), num(hy)), Vec2(num(fx), num(fy))});
  }
  return out;
}
const Sample& nearest(const std::vector<Sample>& s, double t) {
  return *std::min_element(s.begin(), s.end(), [t](const Sample& a, const Sample& b) {
    return std::abs(a.time_s - t) < std::abs(b.time_s - t);
  });
}

class RenderWalkCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("mrknee_render_walk_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const auto r = runProgram("simulate --quiet --set mode=walk --set sim.cycles=3 --set sim.eval_cycles=1 --out " +
                              (*dir_ / "run").string());
    ASSERT_EQ(r.status, 0) << r.output;
    samples_ = new std::vector<Sample>(readSamples(*dir_ / "run" / "timeseries.csv"));
    cycle_s_ = mrknee::io::loadScenario((*dir_ / "run" / "scenario.yaml").string()).gait.cycle_s;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete samples_;
  }
  // Renders with a fixed side camera (flat, no text) and reads the picture back.
  static Image render(const std::string& args, const Vec2& target, double half_height_m, int w, int h,
                      const std::string& name = "frame.png") {
    const fs::path out = *dir_ / name;
    const auto r = runProgram(cameraArgs("render --run " + (*dir_ / "run").string() + " " + args, target, half_height_m, w, h) +
                              " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.output;
    return decodePng(mrknee::testing::slurp(out));
  }
  static std::string cameraArgs(const std::string& args, const Vec2& target, double half_height_m, int w, int h) {
    return args + " --camera side --ortho --fov 30 --samples 1 --no-overlay --no-ghost --width " + std::to_string(w) +
           " --height " + std::to_string(h) + " --target " + std::to_string(target.x()) + "," +
           std::to_string(target.y()) + ",0 --distance " + std::to_string(half_height_m / std::tan(15 * mrknee::kRadPerDeg));
  }
  static fs::path* dir_;
  static std::vector<Sample>* samples_;
  static double cycle_s_;
};
fs::path* RenderWalkCli::dir_ = nullptr;
std::vector<Sample>* RenderWalkCli::samples_ = nullptr;
double RenderWalkCli::cycle_s_ = 0;

TEST_F(RenderWalkCli, AFrameDrawsTheRecordedHipAndTheArrowOnlyInStance) {
  // The sample of the last cycle where the foot is loaded most, and one in mid-swing.
  const Sample *stance = nullptr, *swing = nullptr;
  for (const auto& p : *samples_) {
    if (p.time_s < 2 * cycle_s_) continue;
    if (!stance || p.grf.y() > stance->grf.y()) stance = &p;
    if (!swing || std::abs(p.gait_percent - 80) < std::abs(swing->gait_percent - 80)) swing = &p;
  }
  ASSERT_TRUE(stance && swing);
  ASSERT_GT(stance->grf.y(), 300);
  ASSERT_LT(swing->grf.y(), 1.0);
  for (const Sample* p : {stance, swing}) {
    const Vec2 target(p->hip.x(), 0.5);
    const Image im = render(fmt::format("--at-time {:.6f}", p->time_s), target, 0.6, kW, kH);
    const Vec2 want = toPixel(p->hip, target, 0.6, kW, kH);
    EXPECT_LT((blobOf(im, magenta).centroid - want).norm(), 1.5) << "t = " << p->time_s;
    const Blob arrow = blobOf(im, orange);
    if (p == stance) {
      const double px_per_m = (kH / 2.0) / 0.6, bw = mrknee::biomech::bodyWeight(
          mrknee::io::loadScenario((*dir_ / "run" / "scenario.yaml").string()));
      EXPECT_NEAR(arrow.y1 + 1 - arrow.y0, 0.5 * p->grf.y() / bw * px_per_m, 4.0);
    } else {
      EXPECT_EQ(arrow.n, 0);
    }
  }
}

TEST_F(RenderWalkCli, AStrobeOverStridesSpreadsItsPosesAlongThePath) {
  // Three instants over cycles 2 and 3: the same phase a stride apart.
  const double t0 = cycle_s_, t1 = std::min(3 * cycle_s_, samples_->back().time_s + 0.001);
  std::vector<double> hip_x;
  for (int k = 0; k < 3; ++k) hip_x.push_back(nearest(*samples_, t0 + (t1 - t0) * k / 2).hip.x());
  ASSERT_GT(hip_x[2] - hip_x[0], 2.0);  // it walked
  const int w = 1600, h = 400;
  const Vec2 target(0.5 * (hip_x[0] + hip_x[2]), 0.5);
  const Image im = render("--strobe 3 --strides 2 --cycle 3", target, 0.6, w, h, "strobe.png");
  // The leg's columns, above the ground (y = 0) and below the text's place.
  const int ground_row = static_cast<int>(toPixel(Vec2(0, 0), target, 0.6, w, h).y()) - 2;
  std::vector<bool> used(w, false);
  for (int y = 0; y < ground_row; ++y)
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = pixel(im, x, y);
      used[x] = used[x] || p[0] < 240 || p[1] < 240 || p[2] < 240;
    }
  std::vector<std::pair<int, int>> runs;  // column ranges of legs
  for (int x = 0; x < w; ++x)
    if (used[x]) {
      if (runs.empty() || x > runs.back().second + 10) runs.push_back({x, x});
      else runs.back().second = x;
    }
  ASSERT_EQ(runs.size(), 3u) << "the three poses apart";
  for (int k = 0; k < 3; ++k) {
    const double hip_px = toPixel(Vec2(hip_x[k], 0), target, 0.6, w, h).x();
    EXPECT_LT(runs[k].first, hip_px) << k;
    EXPECT_GT(runs[k].second, hip_px) << k;
    EXPECT_LT(runs[k].second - runs[k].first, 0.8 * (h / 2.0) / 0.6) << "one leg, not several";
  }
}

TEST_F(RenderWalkCli, ATrackedSequenceFollowsTheRecordedHip) {
  // Frames over the last two strides at 5 fps: the tracked camera holds the hip
  // dot in one column, a fixed camera sees it travel.
  const fs::path tracked = *dir_ / "tracked", fixed = *dir_ / "fixed";
  for (const auto& [d, track] : {std::pair{tracked, " --track"}, std::pair{fixed, ""}}) {
    const auto r = runProgram("render --run " + (*dir_ / "run").string() + " --frames " + d.string() +
                              " --strides 2 --fps 5 --samples 1 --no-overlay --no-ghost --width 320 --height 240" + track);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const int n = static_cast<int>(std::floor(2 * cycle_s_ * 5 + 1e-6)) + 1;
  double x_min = 1e9, x_max = -1e9, fixed_min = 1e9, fixed_max = -1e9;
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    ASSERT_TRUE(fs::exists(tracked / name)) << name;
    const Blob a = blobOf(decodePng(mrknee::testing::slurp(tracked / name)), magenta);
    const Blob b = blobOf(decodePng(mrknee::testing::slurp(fixed / name)), magenta);
    x_min = std::min(x_min, a.centroid.x()), x_max = std::max(x_max, a.centroid.x());
    fixed_min = std::min(fixed_min, b.centroid.x()), fixed_max = std::max(fixed_max, b.centroid.x());
  }
  EXPECT_FALSE(fs::exists(tracked / fmt::format("frame_{:05d}.png", n)));
  EXPECT_LT(x_max - x_min, 1.5);
  EXPECT_GT(fixed_max - fixed_min, 100);

  const std::string ffprobe = findProgram("ffprobe");
  if (ffprobe.empty() || findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path video = *dir_ / "walk.mp4";
  const auto r = runProgram("render --run " + (*dir_ / "run").string() + " --video " + video.string() +
                            " --strides 2 --track --fps 5 --width 320 --height 240");
  ASSERT_EQ(r.status, 0) << r.output;
  FILE* p = popen((ffprobe + " -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
                             "-of csv=p=0 " + video.string()).c_str(), "r");
  char buf[64] = "";
  const size_t got = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, got), std::to_string(n) + "\n");
}

}  // namespace
