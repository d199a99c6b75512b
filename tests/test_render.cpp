// viz/: the pictures show the simulated pose. Each part drawn alone in a flat
// colour through a known orthographic side camera lands where the projection
// of its geometry says (within 2 px), at two knee angles; renders repeat
// exactly; a CAD mesh in mm with scale 0.001 lands on the built-in part; a
// video has the frames and size asked for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "base/units.h"
#include "geometry/geometry.h"
#include "viz/viz.h"

namespace {

namespace fs = std::filesystem;
using namespace mrknee::viz;
constexpr int kW = 640, kH = 480;

SceneDesc defaultScene() {
  SceneDesc s;
  s.colors = defaultColors();
  return s;
}

// 1.2 m of the scene over the image's 480 rows: 400 px/m, about the leg's size.
Camera knownCamera() {
  Camera c;
  c.view = "side";
  c.orthographic = true;
  c.fov_deg = 30;
  c.distance_m = 0.6 / std::tan(15 * mrknee::kRadPerDeg);
  c.target_m = Vec3(0.05, -0.5, 0);
  return c;
}

// The camera of knownCamera() by hand: x to the right, y up, 400 px/m, the
// target at the image centre, pixel (i, j) covering [i, i+1] x [j, j+1] from the top left.
Vec2 toPixel(const Vec3& p) {
  const double px_per_m = (kH / 2.0) / 0.6;
  const Camera c = knownCamera();
  return {kW / 2.0 + (p.x() - c.target_m.x()) * px_per_m, kH / 2.0 - (p.y() - c.target_m.y()) * px_per_m};
}

Vec2 rot(double a, const Vec2& v) { return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()}; }

// Each part's frame written out again from MODEL.md and geometry/, apart from
// viz/partFrames: origin and the angle of its y axis from the ground's.
struct Placement {
  Vec2 origin;
  double angle;
};
Placement expectedPlacement(Part part, const LegDims& d, double thigh, double knee) {
  const double shank = thigh - knee;
  const Vec2 c(d.thigh_length_m * std::sin(thigh), -d.thigh_length_m * std::cos(thigh));  // hip at the origin
  const mrknee::geometry::Stations st = mrknee::geometry::stationsOf(d.linkage);
  const Vec2 b = c + rot(thigh, st.b_thigh), dd = c + rot(shank, st.d_shank);
  const Vec2 bd = dd - b;
  const double along_bd = std::atan2(bd.x(), -bd.y());  // -y of the damper's frames toward D
  switch (part) {
    case Part::Thigh: return {c, thigh};
    case Part::KneeLink: return {c, std::atan2((b - c).x(), -(b - c).y())};
    case Part::Shell:
    case Part::Pylon: return {c, shank};
    case Part::DamperBody: return {b, along_bd};
    case Part::Rod: return {dd, along_bd};
    case Part::Foot: return {c + rot(shank, Vec2(0, -d.shank_length_m)), shank};
    default: return {Vec2::Zero(), 0};
  }
}

// The area-weighted centroid of the projected triangles: for a closed convex
// mesh every point of the silhouette is covered twice (front and back), so
// this is the silhouette's centroid. All the built-in parts are convex.
Vec2 projectedCentroid(const TriangleMesh& mesh, const Placement& pl, double* silhouette_px = nullptr) {
  Vec2 sum = Vec2::Zero();
  double area = 0;
  for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
    Vec2 q[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f& v = mesh.positions[i + k];
      const Vec2 g = pl.origin + rot(pl.angle, Vec2(v.x(), v.y()));
      q[k] = toPixel(Vec3(g.x(), g.y(), v.z()));
    }
    const double a = std::abs((q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x()) / 2;
    sum += a * (q[0] + q[1] + q[2]) / 3;
    area += a;
  }
  if (silhouette_px) *silhouette_px = area / 2;
  return sum / area;
}

// Centroid and count of the pixels that are not the (black) background.
Vec2 pixelCentroid(const Image& im, double* count = nullptr) {
  Vec2 sum = Vec2::Zero();
  double n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const uint8_t* p = &im.rgba[(static_cast<size_t>(y) * im.width + x) * 4];
      if (p[0] || p[1] || p[2]) {
        sum += Vec2(x + 0.5, y + 0.5);
        ++n;
      }
    }
  if (count) *count = n;
  return n > 0 ? Vec2(sum / n) : Vec2(NAN, NAN);
}

Image renderPart(Renderer& r, Part part, double thigh, double knee) {
  Pose pose;
  pose.thigh_rad = thigh;
  pose.knee_rad = knee;
  DrawOptions o;
  o.background = {0, 0, 0};
  o.lit = false;  // flat colours: a pixel is the part or the background
  o.only_part = static_cast<int>(part);
  Image im;
  r.render(knownCamera(), {LegInstance{pose}}, o, im);
  return im;
}

TEST(Render, EachPartLandsWhereItsGeometryProjectsAtTwoKneeAngles) {
  Renderer renderer(defaultScene(), kW, kH, 1);
  const LegDims dims;
  double worst = 0;
  for (const double knee_deg : {10.0, 65.0}) {
    const double thigh = 15 * mrknee::kRadPerDeg, knee = knee_deg * mrknee::kRadPerDeg;
    for (Part part : kAllParts) {
      if (part == Part::Terrain) continue;
      double pixels = 0, silhouette = 0;
      const Image im = renderPart(renderer, part, thigh, knee);
      const Vec2 got = pixelCentroid(im, &pixels);
      const Vec2 want = projectedCentroid(renderer.mesh(part), expectedPlacement(part, dims, thigh, knee), &silhouette);
      EXPECT_LT((got - want).norm(), 2.0) << partName(part) << " at knee " << knee_deg << " deg: pixels at ("
                                          << got.transpose() << "), geometry at (" << want.transpose() << ")";
      // And it is the whole part: the pixel count is its silhouette's area.
      EXPECT_NEAR(pixels, silhouette, 0.05 * silhouette + 40) << partName(part);
      worst = std::max(worst, (got - want).norm());
    }
  }
  std::cout << "largest centroid offset: " << worst << " px\n";
}

TEST(Render, AWrongKneeAngleWouldBeSeen) {
  // The foot at 10 deg against the geometry of 65 deg: far apart, so the test above discriminates.
  Renderer renderer(defaultScene(), kW, kH, 1);
  const Vec2 at10 = pixelCentroid(renderPart(renderer, Part::Foot, 15 * mrknee::kRadPerDeg, 10 * mrknee::kRadPerDeg));
  const Vec2 want65 = projectedCentroid(renderer.mesh(Part::Foot), expectedPlacement(Part::Foot, LegDims{}, 15 * mrknee::kRadPerDeg, 65 * mrknee::kRadPerDeg));
  EXPECT_GT((at10 - want65).norm(), 50.0);
}

TEST(Render, TheDamperDrawnIsTheSimulationsLength) {
  const LegDims dims;
  const mrknee::geometry::Stations st = mrknee::geometry::stationsOf(dims.linkage);
  for (const double knee : {0.05, 0.6, 1.1}) {
    const LegPoints p = legPoints(dims, Vec2(0.3, 0.9), 0.2, knee);
    EXPECT_NEAR((p.d - p.b).norm(), mrknee::geometry::damperKinematics(st, knee).length_m, 1e-12);
    const auto f = partFrames(dims, Vec2(0.3, 0.9), 0.2, knee);
    // The rod's eye is at D and the body's at B: the rod slides out by the change of |BD|.
    EXPECT_NEAR((f[int(Part::Rod)].translation() - f[int(Part::DamperBody)].translation()).norm(), (p.d - p.b).norm(), 1e-12);
  }
}

TEST(Render, MultisamplingChangesOnlyTheEdges) {
  // The 4x multisampled picture (resolved over the rectangle the parts cover)
  // has the same silhouette as the single-sampled one, within its edge pixels.
  Renderer one(defaultScene(), kW, kH, 1), four(defaultScene(), kW, kH, 4);
  for (Part part : {Part::Thigh, Part::Foot, Part::Rod}) {
    double n1 = 0, n4 = 0;
    const Vec2 c1 = pixelCentroid(renderPart(one, part, 0.3, 0.9), &n1);
    const Vec2 c4 = pixelCentroid(renderPart(four, part, 0.3, 0.9), &n4);
    EXPECT_LT((c1 - c4).norm(), 0.5) << partName(part);
    EXPECT_NEAR(n4, n1, 0.03 * n1 + 100) << partName(part);  // edge pixels partly covered count in n4
  }
}

TEST(Render, TheGhostShowsWhereTheReferenceDiffers) {
  Renderer r(defaultScene(), kW, kH, 1);
  auto changedPixels = [&](double knee_ref) {
    Pose pose;
    pose.thigh_rad = 0.2;
    pose.knee_rad = 0.8;
    pose.knee_ref_rad = knee_ref;
    Image with, without;
    r.render(knownCamera(), {LegInstance{pose}, LegInstance{pose, 0.35f, 0.005, true}}, DrawOptions{}, with);
    r.render(knownCamera(), {LegInstance{pose}}, DrawOptions{}, without);
    size_t n = 0;
    for (size_t i = 0; i < with.rgba.size(); i += 4) n += with.rgba[i] != without.rgba[i] || with.rgba[i + 1] != without.rgba[i + 1];
    return n;
  };
  const size_t tracking = changedPixels(0.8), off_by_30deg = changedPixels(0.8 + 30 * mrknee::kRadPerDeg);
  EXPECT_GT(off_by_30deg, 5000u);               // the ghost shank is seen beside the leg
  EXPECT_LT(tracking * 10, off_by_30deg);       // and hides behind it when the knee tracks
}

TEST(Render, TheFootIsFittedToTheContactSpheres) {
  // The sole of the picture is where the simulation's heel and toe spheres touch the ground.
  for (const bool changed : {false, true}) {
    SceneDesc s = defaultScene();
    if (changed) {
      s.dims.heel_m = Vec2(-0.03, -0.05);
      s.dims.toe_m = Vec2(0.20, -0.05);
      s.dims.foot_radius_m = 0.015;
    }
    Renderer r(s, 64, 64, 1);
    Eigen::AlignedBox3f box;
    for (const auto& v : r.mesh(Part::Foot).positions) box.extend(v);
    EXPECT_NEAR(box.min().x(), s.dims.heel_m.x() - s.dims.foot_radius_m, 1e-6);
    EXPECT_NEAR(box.max().x(), s.dims.toe_m.x() + s.dims.foot_radius_m, 1e-6);
    EXPECT_NEAR(box.min().y(), s.dims.heel_m.y() - s.dims.foot_radius_m, 1e-6);
  }
}

Image renderDefault(Renderer& r) {
  Pose pose;
  pose.thigh_rad = 0.2;
  pose.knee_rad = 1.0;
  pose.knee_ref_rad = 1.1;
  Image im;
  r.render(knownCamera(), {LegInstance{pose}, LegInstance{pose, 0.35f, 0.005, true}}, DrawOptions{}, im);
  drawOverlay(im, poseOverlay(pose));
  return im;
}

TEST(Render, TheSameRenderTwiceIsTheSameImage) {
  Renderer a(defaultScene(), kW, kH, 4);
  const Image first = renderDefault(a), second = renderDefault(a);
  EXPECT_TRUE(first.rgba == second.rgba);
  Renderer b(defaultScene(), kW, kH, 4);  // a second context in the same process
  EXPECT_TRUE(renderDefault(b).rgba == first.rgba);
  EXPECT_TRUE(renderDefault(a).rgba == first.rgba);
}

TEST(Render, AnImageHasTheRequestedSizeAndIsNotEmpty) {
  Renderer r(defaultScene(), 320, 200, 4);
  Image im;
  Pose pose;
  pose.knee_rad = 0.5;
  r.render(knownCamera(), {LegInstance{pose}}, DrawOptions{}, im);
  ASSERT_EQ(im.width, 320);
  ASSERT_EQ(im.height, 200);
  ASSERT_EQ(im.rgba.size(), 320u * 200 * 4);
  size_t drawn = 0;
  for (size_t i = 0; i < im.rgba.size(); i += 4) drawn += im.rgba[i] != 255 || im.rgba[i + 1] != 255 || im.rgba[i + 2] != 255;
  EXPECT_GT(drawn, im.rgba.size() / 4 / 50);  // the leg covers more than 2 % of the picture
  EXPECT_LT(drawn, im.rgba.size() / 4 / 2);
  const std::string png = encodePng(im);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](size_t at) {
    return (unsigned(uint8_t(png[at])) << 24) | (unsigned(uint8_t(png[at + 1])) << 16) | (unsigned(uint8_t(png[at + 2])) << 8) |
           unsigned(uint8_t(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 320u);  // IHDR width and height
  EXPECT_EQ(be32(20), 200u);
}

// The built-in foot written as a CAD export: in mm, Z up (so rotated -90 deg
// about x from the part's frame), its origin 20 mm behind the part's.
fs::path writeCadFoot() {
  const fs::path out = fs::temp_directory_path() / ("mrknee-cad-foot-" + std::to_string(::getpid()) + ".obj");
  std::ifstream in(builtInMeshDir() + "/foot.obj");
  std::ofstream o(out);
  for (std::string line; std::getline(in, line);) {
    double x, y, z;
    if (line.rfind("v ", 0) == 0 && std::sscanf(line.c_str(), "v %lf %lf %lf", &x, &y, &z) == 3) {
      // file = Rx(90)^-1 (p - offset) / scale with offset (0.02, 0, 0), scale 0.001.
      o << "v " << (x - 0.02) * 1000 << ' ' << z * 1000 << ' ' << -y * 1000 << "\n";
    } else if (line.rfind("vn ", 0) == 0 && std::sscanf(line.c_str(), "vn %lf %lf %lf", &x, &y, &z) == 3) {
      o << "vn " << x << ' ' << z << ' ' << -y << "\n";
    } else {
      o << line << "\n";
    }
  }
  return out;
}

TEST(Render, AUserMeshInMmWithScaleLandsOnTheBuiltInPart) {
  const fs::path cad = writeCadFoot();
  SceneDesc user = defaultScene();
  user.meshes[int(Part::Foot)] = {cad.string(), Vec3(0.02, 0, 0), Vec3(90, 0, 0), 0.001};
  Renderer built_in(defaultScene(), kW, kH, 1), theirs(user, kW, kH, 1);
  for (const double knee : {0.2, 1.0}) {
    const Image a = renderPart(built_in, Part::Foot, 0.1, knee), b = renderPart(theirs, Part::Foot, 0.1, knee);
    double na = 0, nb = 0;
    EXPECT_LT((pixelCentroid(a, &na) - pixelCentroid(b, &nb)).norm(), 0.1);
    EXPECT_NEAR(na, nb, 0.005 * na);
  }
  fs::remove(cad);
}

TEST(Render, AMissingMeshFileIsBadInputNamingIt) {
  SceneDesc s = defaultScene();
  s.meshes[int(Part::Shell)].file = "/nonexistent/shell.stl";
  try {
    Renderer r(s, 64, 64, 1);
    FAIL();
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/shell.stl"), std::string::npos) << e.what();
  }
}

TEST(Render, AVideoHasTheFramesAndSizeAskedFor) {
  const std::string ffprobe = findProgram("ffprobe");
  if (ffprobe.empty() || findProgram("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path out = fs::temp_directory_path() / ("mrknee-video-" + std::to_string(::getpid()) + ".mp4");
  Renderer r(defaultScene(), 320, 240, 4);
  {
    VideoWriter video(out.string(), 320, 240, 24);
    Image im;
    for (int k = 0; k < 12; ++k) {
      Pose pose;
      pose.knee_rad = 0.1 * k;
      r.render(knownCamera(), {LegInstance{pose}}, DrawOptions{}, im);
      video.add(im);
    }
    video.finish();
  }
  const std::string cmd = ffprobe + " -v error -count_frames -select_streams v:0 -show_entries "
                                    "stream=nb_read_frames,width,height -of csv=p=0 " + out.string();
  FILE* p = popen(cmd.c_str(), "r");
  char buf[256] = "";
  const size_t n = fread(buf, 1, sizeof buf - 1, p);
  pclose(p);
  EXPECT_EQ(std::string(buf, n), "320,240,12\n");
  fs::remove(out);
}

}  // namespace
