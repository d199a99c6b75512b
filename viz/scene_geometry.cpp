// The geometry of what the renderer draws (viz/scene_geometry.h): matrices,
// the terrain's slabs and the markers' generated meshes; no OpenGL.
#include "viz/scene_geometry.h"

#include <cmath>

namespace mrknee::viz {

Eigen::Matrix4d lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// glOrtho and gluPerspective.
Eigen::Matrix4d projection(const Camera& c, double aspect, double near_m, double far_m) {
  const double half_h = c.distance_m * std::tan(c.fov_deg * M_PI / 360.0), half_w = half_h * aspect;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (c.orthographic) {
    p(0, 0) = 1 / half_w;
    p(1, 1) = 1 / half_h;
    p(2, 2) = -2 / (far_m - near_m);
    p(2, 3) = -(far_m + near_m) / (far_m - near_m);
    p(3, 3) = 1;
  } else {
    p(0, 0) = near_m / (half_w * near_m / c.distance_m);
    p(1, 1) = near_m / (half_h * near_m / c.distance_m);
    p(2, 2) = -(far_m + near_m) / (far_m - near_m);
    p(2, 3) = -2 * far_m * near_m / (far_m - near_m);
    p(3, 2) = -1;
  }
  return p;
}

// The terrain as slabs of the unit mesh, one per segment of the profile, with
// the level ground beyond its ends drawn 20 m further.
std::vector<Eigen::Affine3d> terrainSlabs(std::vector<Vec2> profile) {
  constexpr double kBeyondM = 20.0, kDepthM = 0.3, kWidthM = 0.8;
  std::vector<Eigen::Affine3d> slabs;
  if (profile.empty()) return slabs;
  profile.insert(profile.begin(), profile.front() - Vec2(kBeyondM, 0));
  profile.push_back(profile.back() + Vec2(kBeyondM, 0));
  for (size_t i = 0; i + 1 < profile.size(); ++i) {
    const Vec2 d = profile[i + 1] - profile[i];
    if (d.norm() < 1e-9) continue;
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.translate(Vec3(profile[i].x(), profile[i].y(), 0));
    t.rotate(Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Vec3::UnitZ()));
    t.scale(Vec3(d.norm(), kDepthM, kWidthM));
    slabs.push_back(t);
  }
  return slabs;
}

namespace {
// Wound counter-clockwise seen from the side its normals point to, as the
// built-in meshes are: the shader lights the front faces by their normals.
void addTriangle(TriangleMesh& m, const Eigen::Vector3f (&p)[3], const Eigen::Vector3f (&n)[3]) {
  const bool turned = (p[1] - p[0]).cross(p[2] - p[0]).dot(n[0] + n[1] + n[2]) < 0;
  for (int k : {0, turned ? 2 : 1, turned ? 1 : 2}) {
    m.positions.push_back(p[k]);
    m.normals.push_back(n[k]);
  }
}

}  // namespace

TriangleMesh revolved(bool cone) {
  constexpr int kSides = 16;
  TriangleMesh m;
  // The cone's side normal leans up by the half angle of a radius-1, height-1 cone.
  const float up = cone ? 1.0f : 0.0f;
  for (int i = 0; i < kSides; ++i) {
    const float a0 = 2 * float(M_PI) * i / kSides, a1 = 2 * float(M_PI) * (i + 1) / kSides;
    const Eigen::Vector3f r0(std::cos(a0), 0, std::sin(a0)), r1(std::cos(a1), 0, std::sin(a1));
    const Eigen::Vector3f n0 = (r0 + Eigen::Vector3f(0, up, 0)).normalized(), n1 = (r1 + Eigen::Vector3f(0, up, 0)).normalized();
    const Eigen::Vector3f top(0, 1, 0), bottom(0, 0, 0), down(0, -1, 0), yup(0, 1, 0);
    const Eigen::Vector3f t0 = cone ? top : Eigen::Vector3f(r0 + top), t1 = cone ? top : Eigen::Vector3f(r1 + top);
    addTriangle(m, {r0, t0, r1}, {n0, n0, n1});
    if (!cone) {
      addTriangle(m, {r1, t0, t1}, {n1, n0, n1});
      addTriangle(m, {t0, top, t1}, {yup, yup, yup});
    }
    addTriangle(m, {r0, r1, bottom}, {down, down, down});
  }
  return m;
}

TriangleMesh sphere() {
  constexpr int kAround = 16, kRings = 10;
  TriangleMesh m;
  auto at = [](int i, int j) {
    const float a = 2 * float(M_PI) * i / kAround, b = float(M_PI) * j / kRings;
    return Eigen::Vector3f(std::sin(b) * std::cos(a), std::cos(b), std::sin(b) * std::sin(a));
  };
  for (int j = 0; j < kRings; ++j)
    for (int i = 0; i < kAround; ++i) {
      const Eigen::Vector3f a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
      addTriangle(m, {a, c, b}, {a, c, b});
      addTriangle(m, {b, c, d}, {b, c, d});
    }
  return m;
}

Eigen::Affine3d placed(const Vec2& origin, double angle_rad, const Vec3& scale, double lift_m) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(Vec3(origin.x(), origin.y(), 0));
  t.rotate(Eigen::AngleAxisd(angle_rad, Vec3::UnitZ()));
  t.translate(Vec3(0, lift_m, 0));
  t.scale(scale);
  return t;
}

// The unit cylinder (kShaft) from a to b with radius r, and the unit sphere at c with radius r.
Eigen::Affine3d segment(const Vec3& a, const Vec3& b, double r) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(a);
  t.rotate(Eigen::Quaterniond::FromTwoVectors(Vec3::UnitY(), b - a));
  t.scale(Vec3(r, (b - a).norm(), r));
  return t;
}
Eigen::Affine3d ball(const Vec3& c, double r) {
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(c);
  t.scale(r);
  return t;
}

}  // namespace mrknee::viz
