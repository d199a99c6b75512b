#include "biomech/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrknee::biomech {

using namespace SimTK;

namespace {
constexpr double kFar = 1e3;  // metres: the profile's ends, far beyond any walk
}

TerrainProfile::TerrainProfile(const TerrainParams& p) {
  const double x0 = p.feature_x_m;
  if (p.type == "ramp") {
    slope_ = std::tan(p.incline_rad);
    v_ = {Vec2(-kFar, -kFar * slope_), Vec2(kFar, kFar * slope_)};
  } else if (p.type == "stairs") {
    v_ = {Vec2(-kFar, 0)};
    for (int i = 0; i < p.stair_count; ++i) {
      v_.push_back(Vec2(x0 + i * p.stair_run_m, i * p.stair_rise_m));
      v_.push_back(Vec2(x0 + i * p.stair_run_m, (i + 1) * p.stair_rise_m));
    }
    const double top = p.stair_count * p.stair_rise_m;
    v_.push_back(Vec2(x0 + p.stair_count * p.stair_run_m, top));
    v_.push_back(Vec2(kFar, top));
    slope_ = p.stair_rise_m / p.stair_run_m;
  } else if (p.type == "obstacle") {
    const double h = p.obstacle_height_m, x1 = x0 + p.obstacle_length_m;
    v_ = {Vec2(-kFar, 0), Vec2(x0, 0), Vec2(x0, h), Vec2(x1, h), Vec2(x1, 0), Vec2(kFar, 0)};
  } else {
    v_ = {Vec2(-kFar, 0), Vec2(kFar, 0)};
  }
}

double TerrainProfile::height(double x) const {
  // The highest point of the profile above x (a vertical wall belongs to the step above it).
  double h = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < v_.size(); ++i) {
    const Vec2 &a = v_[i], &b = v_[i + 1];
    if (x < std::min(a[0], b[0]) || x > std::max(a[0], b[0])) continue;
    const double y = (a[0] == b[0]) ? std::max(a[1], b[1]) : a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]);
    h = std::max(h, y);
  }
  return h;
}

TerrainProfile::Nearest TerrainProfile::nearest(const Vec2& c) const {
  Nearest best{Vec2(0), std::numeric_limits<double>::infinity(), false};
  for (size_t i = 0; i + 1 < v_.size(); ++i) {
    const Vec2 &a = v_[i], ab = v_[i + 1] - v_[i];
    const double t = std::clamp(dot(c - a, ab) / dot(ab, ab), 0.0, 1.0);
    const Vec2 q = a + t * ab;
    const double d = (c - q).norm();
    if (d < best.distance) best = {q, d, false};
  }
  best.inside = c[1] < height(c[0]);
  return best;
}

FootContactElement::Contact FootContactElement::contact(const State& s, int i) const {
  const ContactSphere& sp = spheres_[i];
  const Vec3 c3 = shank_.findStationLocationInGround(s, sp.station);
  const TerrainProfile::Nearest n = terrain_.nearest(Vec2(c3[0], c3[1]));
  // Signed distance of the centre from the surface: negative below it.
  const double signed_d = n.inside ? -n.distance : n.distance;
  Contact out{{0.0, signed_d - sp.radius_m, n.point}, Vec3(0), Vec3(0, 1, 0)};
  const double depth = -out.r.gap_m;
  if (depth <= 0 || n.distance < 1e-12) return out;
  // The normal points from the ground to the centre (out of the ground).
  Vec2 normal = (Vec2(c3[0], c3[1]) - n.point) / n.distance;
  if (n.inside) normal = -normal;
  const Vec3 nrm(normal[0], normal[1], 0);
  const Vec3 v = shank_.findStationVelocityInGround(s, sp.station);
  const double depth_rate = -dot(v, nrm);
  const double fn = std::max(0.0, p_.stiffness_n_per_m15 * std::pow(depth, 1.5) * (1 + 1.5 * p_.dissipation_s_per_m * depth_rate));
  const Vec3 vt = v - dot(v, nrm) * nrm;
  const double speed = vt.norm();
  const Vec3 ft = speed > 0 ? -p_.friction * fn * std::tanh(speed / p_.transition_m_s) * vt / speed : Vec3(0);
  out.r.normal_force_n = fn;
  out.force = fn * nrm + ft;
  out.normal = nrm;
  return out;
}

FootContactElement::Reading FootContactElement::read(const State& s, int i) const { return contact(s, i).r; }

void FootContactElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  for (int i = 0; i < sphereCount(); ++i) {
    const Contact c = contact(s, i);
    if (c.r.normal_force_n > 0) {
      // Applied at the sphere's lowest point toward the ground (the contact point).
      const Vec3 p_ground = shank_.findStationLocationInGround(s, spheres_[i].station);
      const Vec3 arm_ground = -spheres_[i].radius_m * c.normal;
      const Vec3 station = shank_.findStationAtGroundPoint(s, p_ground + arm_ground);
      shank_.applyForceToBodyPoint(s, station, c.force, body_forces);
    }
  }
}

}  // namespace mrknee::biomech
