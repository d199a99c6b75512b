// Issue 25, item 4: walking pictures draw the person, not one leg under a dot:
// the trunk, pelvis and head above the recorded hip and the sound leg from the
// hip to its recorded foot (viz/body.cpp); and the overlay's lines have a band
// of their own above the drawing (render/picture.cpp, cameraFor).
#include <gtest/gtest.h>

#include <cmath>

#include "base/units.h"
#include "biomech/biomech.h"
#include "render/picture.h"
#include "render/scene.h"
#include "viz/viz.h"

namespace {

using namespace mrknee;
using viz::Vec2;
constexpr int kW = 640, kH = 480;

// An orthographic side camera showing half_height_m above and below the target.
viz::Camera sideCamera(const Vec2& target, double half_height_m) {
  viz::Camera c;
  c.view = "side";
  c.orthographic = true;
  c.fov_deg = 30;
  c.distance_m = half_height_m / std::tan(15 * kRadPerDeg);
  c.target_m = viz::Vec3(target.x(), target.y(), 0);
  return c;
}

// A flat colour as the framebuffer stores it (8 bits, no lighting, no multisampling): within 1.
bool is(const uint8_t* p, const viz::Rgb& c) {
  return std::abs(p[0] - c.r * 255) <= 1 && std::abs(p[1] - c.g * 255) <= 1 && std::abs(p[2] - c.b * 255) <= 1;
}

struct Count {
  int n = 0, x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
};
Count pixelsOf(const viz::Image& im, const viz::Rgb& c, int rows_below = -1) {
  Count k;
  for (int y = 0; y < (rows_below < 0 ? im.height : rows_below); ++y)
    for (int x = 0; x < im.width; ++x)
      if (is(&im.rgba[(static_cast<size_t>(y) * im.width + x) * 4], c)) {
        ++k.n;
        k.x0 = std::min(k.x0, x), k.x1 = std::max(k.x1, x), k.y0 = std::min(k.y0, y), k.y1 = std::max(k.y1, y);
      }
  return k;
}

}  // namespace

TEST(RenderBody, TheTrunkIsAboveTheHipAndTheSoundLegReachesItsFoot) {
  viz::SceneDesc scene;
  scene.colors = viz::defaultColors();
  viz::Renderer r(scene, kW, kH, 1);
  const double half = 1.0, px_per_m = (kH / 2.0) / half;
  const Vec2 target(0, 0.9);
  viz::Pose p;
  p.walking = true;
  p.hip_m = Vec2(0, 0.95);
  p.thigh_rad = p.knee_ref_rad = 10 * kRadPerDeg;
  p.knee_rad = 5 * kRadPerDeg;
  p.sound_foot_m = Vec2(-0.15, 0.0);  // behind, on the ground, within the leg's reach: late stance
  p.sound_stance = true;
  viz::DrawOptions o;
  o.lit = false;
  o.background = {0, 0, 0};
  o.body = true;
  viz::Image im;
  r.render(sideCamera(target, half), {viz::LegInstance{p}}, o, im);
  const int hip_row = static_cast<int>(kH / 2.0 - (p.hip_m.y() - target.y()) * px_per_m);
  // The trunk: from the hip to the shoulder, 0.288 of a 1.83 m body (Winter; viz/body.cpp), about 0.2 m wide.
  const Count trunk = pixelsOf(im, o.body_color, hip_row - 10);
  EXPECT_GT(trunk.n, 0.5 * (0.5 * px_per_m) * (0.2 * px_per_m)) << "no trunk above the hip";
  EXPECT_LT(trunk.y0, hip_row - 0.5 * px_per_m) << "the trunk reaches half a metre above the hip";
  // The sound leg: from the hip down to its foot on the ground (y = 0), behind the prosthesis.
  const Count sound = pixelsOf(im, o.sound_leg_color);
  ASSERT_GT(sound.n, 500);
  const int ground_row = static_cast<int>(kH / 2.0 + target.y() * px_per_m);
  EXPECT_NEAR(sound.y1 + 1, ground_row, 2.0) << "the sound foot stands on the ground";
  EXPECT_LT(sound.x0, kW / 2.0 - (0.15 + 0.05) * px_per_m) << "its heel behind the foot point";
  // Beyond the straight leg's reach (0.89 m from a hip 0.95 m up): the foot still meets its footprint.
  p.sound_foot_m = Vec2(-0.4, 0.0);
  r.render(sideCamera(target, half), {viz::LegInstance{p}}, o, im);
  const Count far = pixelsOf(im, o.sound_leg_color);
  EXPECT_NEAR(far.y1 + 1, ground_row, 2.0) << "the far footprint is reached";
  EXPECT_NEAR(far.x0, kW / 2.0 - 0.4 * px_per_m, 0.03 * px_per_m) << "at the footprint, within the foot's radius";
  // Without it (the bench, or DrawOptions::body off): neither colour.
  o.body = false;
  r.render(sideCamera(target, half), {viz::LegInstance{p}}, o, im);
  EXPECT_EQ(pixelsOf(im, o.body_color).n, 0);
  EXPECT_EQ(pixelsOf(im, o.sound_leg_color).n, 0);
}

// A walk as `mrknee render` draws it: the drawing includes the person, and the
// band the overlay's lines take is left to them at every instant of a stride
// (on main the fitted camera put the thigh and the hip dot across the text).
TEST(RenderBody, AWalkingFrameKeepsTheOverlaysBandClearAndDrawsThePerson) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  s.sim.cycles = 2;
  s.sim.eval_cycles = 1;
  const auto model = biomech::describe(s);
  const biomech::RunResult run = biomech::run(model);
  ASSERT_TRUE(run.complete) << run.failure;
  render::Recording rec{model->scenario, render::posesOf(run)};
  render::placeHip(rec.scenario, rec.poses, &model->gait);
  render::PictureOptions o;
  o.width = kW, o.height = kH, o.samples = 1;
  render::Drawing d = render::drawingOf(o, rec);
  ASSERT_TRUE(d.draw.body);
  d.draw.lit = false;  // flat colours, to find the body's
  const double T = rec.scenario.gait.cycle_s;
  const int band = viz::overlayHeight(kH, 5);
  for (int pct = 0; pct < 100; pct += 10) {
    const viz::Pose pose = viz::poseAt(rec.poses, T * (1 + pct / 100.0));
    ASSERT_LE(render::frameOverlay(rec, pose, d.markers).size(), 5u);
    ASSERT_TRUE(pose.sound_foot_m.allFinite()) << "the recording holds the sound foot";
    viz::Image im;
    d.renderer->render(render::cameraFor(o, rec, {pose}), render::legAndGhost(pose, true), d.draw, im);
    int in_band = 0, drawn = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const uint8_t* px = &im.rgba[(static_cast<size_t>(y) * kW + x) * 4];
        const bool ink = px[0] != 255 || px[1] != 255 || px[2] != 255;
        drawn += ink;
        in_band += ink && y < band;
      }
    EXPECT_EQ(in_band, 0) << pct << " %: the drawing crosses the overlay's " << band << " rows";
    EXPECT_GT(drawn, 0.05 * kW * kH) << pct << " %";
    EXPECT_GT(pixelsOf(im, d.draw.body_color).n, 1000) << pct << " %: no trunk";
    EXPECT_GT(pixelsOf(im, d.draw.sound_leg_color).n, 300) << pct << " %: no sound leg";
  }
}
