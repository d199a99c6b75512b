#include "biomech/terrain.h"

#include <cstring>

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
  if (p.type == TerrainType::Ramp) {
    slope_ = std::tan(p.incline_rad);
    v_ = {Vec2(-kFar, -kFar * slope_), Vec2(kFar, kFar * slope_)};
  } else if (p.type == TerrainType::Stairs) {
    const double rise = stairSign(p) * p.stair_rise_m;
    v_ = {Vec2(-kFar, 0)};
    for (int i = 0; i < p.stair_count; ++i) {
      v_.push_back(Vec2(x0 + i * p.stair_run_m, i * rise));
      v_.push_back(Vec2(x0 + i * p.stair_run_m, (i + 1) * rise));
    }
    const double top = p.stair_count * rise;
    v_.push_back(Vec2(x0 + p.stair_count * p.stair_run_m, top));
    v_.push_back(Vec2(kFar, top));
    slope_ = rise / p.stair_run_m;
  } else if (p.type == TerrainType::Obstacle) {
    const double h = p.obstacle_height_m, x1 = x0 + p.obstacle_length_m;
    v_ = {Vec2(-kFar, 0), Vec2(x0, 0), Vec2(x0, h), Vec2(x1, h), Vec2(x1, 0), Vec2(kFar, 0)};
  } else {
    v_ = {Vec2(-kFar, 0), Vec2(kFar, 0)};
  }
}

double TerrainProfile::slopeUnder(double x) const {
  constexpr double kHalfBaseM = 0.01;
  return (height(x + kHalfBaseM) - height(x - kHalfBaseM)) / (2 * kHalfBaseM);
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

namespace {
constexpr double kAirRelaxS = 5e-3;  // a bristle off the ground relaxes with this time constant
}

void FootContactElement::realizeTopology(State& s) const {
  if (bristle()) bristle_z_ = forces_.allocateZ(s, Vector(sphereCount(), 0.0));
}

FootContactElement::Contact FootContactElement::contact(const State& s, int i) const {
  const Vector& y = s.getY();
  if (!y.hasContiguousData()) return computeContact(s, i);
  const double* d = y.getContiguousScalarData();
  const size_t n = static_cast<size_t>(y.size());
  if (s.getTime() != memo_t_ || memo_y_.size() != n || std::memcmp(d, memo_y_.data(), n * sizeof(double)) != 0) {
    memo_t_ = s.getTime();
    memo_y_.assign(d, d + n);
    memo_.resize(spheres_.size());
    memo_valid_.assign(spheres_.size(), 0);
  }
  if (!memo_valid_[i]) memo_[i] = computeContact(s, i), memo_valid_[i] = 1;
  return memo_[i];
}

FootContactElement::Contact FootContactElement::computeContact(const State& s, int i) const {
  const ContactSphere& sp = spheres_[i];
  const Vec3 c3 = shank_.findStationLocationInGround(s, sp.station);
  const TerrainProfile::Nearest n = terrain_.nearest(Vec2(c3[0], c3[1]));
  // Signed distance of the centre from the surface: negative below it.
  const double signed_d = n.inside ? -n.distance : n.distance;
  Contact out{{0.0, signed_d - sp.radius_m, n.point, Vec3(0), c3, Vec3(0, 1, 0)}, Vec3(0, 1, 0), Vec3(0), 0.0};
  const double depth = -out.r.gap_m;
  const double z = bristle() ? forces_.getZ(s)[bristle_z_ + i] : 0.0;
  if (depth <= 0 || n.distance < 1e-12) {
    out.bristle_rate = -z / kAirRelaxS;
    return out;
  }
  // The normal points from the ground to the centre (out of the ground).
  Vec2 normal = (Vec2(c3[0], c3[1]) - n.point) / n.distance;
  if (n.inside) normal = -normal;
  const Vec3 nrm(normal[0], normal[1], 0);
  out.normal = nrm;
  out.r.normal = nrm;
  out.r.contact_point = c3 - sp.radius_m * nrm;
  // The foot is rigid and rotates: friction sees the velocity of the contact point.
  const Vec3 v = shank_.findStationVelocityInGround(s, shank_.findStationAtGroundPoint(s, out.r.contact_point));
  out.velocity = v;
  const double depth_rate = -dot(v, nrm);
  const double fn = std::max(0.0, p_.stiffness_n_per_m15 * std::pow(depth, 1.5) * (1 + 1.5 * p_.dissipation_s_per_m * depth_rate));
  const Vec3 tangent(-nrm[1], nrm[0], 0);  // along the surface, forward on level ground
  const double vt = dot(v, tangent);
  double ft = 0;
  if (bristle()) {
    const double z_s = std::max(p_.friction * fn / p_.bristle_stiffness_n_per_m, p_.bristle_min_m);
    out.bristle_rate = vt - std::abs(vt) * z / z_s;
    const double cone = p_.friction * fn;
    ft = std::clamp(-(p_.bristle_stiffness_n_per_m * z + p_.bristle_damping_ns_per_m * out.bristle_rate), -cone, cone);
  } else {
    ft = -p_.friction * fn * std::tanh(vt / p_.transition_m_s);
  }
  out.r.normal_force_n = fn;
  out.r.force = fn * nrm + ft * tangent;
  return out;
}

FootContactElement::Reading FootContactElement::read(const State& s, int i) const { return contact(s, i).r; }

void FootContactElement::realizeAcceleration(const State& s) const {
  if (!bristle()) return;
  Vector& zdot = forces_.updZDot(s);
  for (int i = 0; i < sphereCount(); ++i) zdot[bristle_z_ + i] = contact(s, i).bristle_rate;
}

double FootContactElement::power(const State& s) const {
  double p = 0;
  for (int i = 0; i < sphereCount(); ++i) {
    const Contact c = contact(s, i);
    p += dot(c.r.force, c.velocity);
  }
  return p;
}

double FootContactElement::elasticEnergy(const State& s) const {
  double e = 0;
  for (int i = 0; i < sphereCount(); ++i) {
    const double depth = -read(s, i).gap_m;
    if (depth > 0) e += 0.4 * p_.stiffness_n_per_m15 * std::pow(depth, 2.5);
  }
  return e;
}

void FootContactElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  for (int i = 0; i < sphereCount(); ++i) {
    const Contact c = contact(s, i);
    if (c.r.normal_force_n > 0)
      shank_.applyForceToBodyPoint(s, shank_.findStationAtGroundPoint(s, c.r.contact_point), c.r.force, body_forces);
  }
}

}  // namespace mrknee::biomech
