// The person around a walking prosthesis, as the pictures draw it (viz.h,
// bodyPoints): the rig's body is a point mass on the hip (docs/GAIT_RIG.md), so
// the trunk, head and pelvis are drawn upright above the recorded hip, and the
// virtual sound leg from the hip to its recorded foot.
#include <algorithm>
#include <cmath>

#include "viz/viz.h"

namespace mrknee::viz {

namespace {
// Segment lengths as fractions of the body height H (Winter, Biomechanics and
// Motor Control of Human Movement, 4th ed. 2009, Fig. 4.1): the hip (greater
// trochanter) at 0.530 H, the shoulder at 0.818 H, the top of the head at 1.0 H,
// the head 0.130 H high (chin to top), the hip width 0.191 H. H is the one that
// puts the hip of this leg (thigh, shank and the foot's sole) at 0.530 H.
constexpr double kHipH = 0.530, kShoulderH = 0.818, kHeadH = 0.130, kHipWidthH = 0.191;
}  // namespace

BodyPoints bodyPoints(const LegDims& dims, const Pose& pose) {
  const double sole_m = -dims.heel_m.y() + dims.foot_radius_m;  // ankle above the sole (80 mm by default)
  const double height = (dims.thigh_length_m + dims.shank_length_m + sole_m) / kHipH;
  BodyPoints b;
  const Vec2 hip = pose.hip_m;
  b.pelvis_top = hip + Vec2(0, 0.05 * height);
  b.shoulder = hip + Vec2(0, (kShoulderH - kHipH) * height);
  b.head_radius_m = 0.5 * kHeadH * height;
  b.head = b.shoulder + Vec2(0, (1.0 - kShoulderH) * height - b.head_radius_m);
  // The hip joints half the hip width apart; the prosthesis at z = 0, the sound side behind.
  b.sound_z_m = -0.5 * kHipWidthH * height;
  b.pelvis_z0_m = 0.25 * kHipWidthH * height;
  b.pelvis_z1_m = b.sound_z_m - 0.25 * kHipWidthH * height;
  if (!pose.sound_foot_m.allFinite()) return b;
  b.sound_leg = true;
  // The sound foot's ankle as high above its sole as the prosthetic foot's.
  const double ankle_up = sole_m;
  b.sound_ankle = pose.sound_foot_m + Vec2(0, ankle_up);
  // The knee forward of the hip-ankle line, the thigh and shank as the prosthesis side's.
  const double l1 = dims.thigh_length_m, l2 = dims.shank_length_m;
  const Vec2 to_ankle = b.sound_ankle - hip;
  const double d = std::clamp(to_ankle.norm(), std::abs(l1 - l2) + 1e-6, l1 + l2);
  const double along = std::atan2(to_ankle.y(), to_ankle.x());
  const double open = std::acos(std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0));
  const Vec2 k1 = hip + l1 * Vec2(std::cos(along + open), std::sin(along + open));
  const Vec2 k2 = hip + l1 * Vec2(std::cos(along - open), std::sin(along - open));
  b.sound_knee = k1.x() >= k2.x() ? k1 : k2;
  // A level foot from the heel to the toe, as the prosthetic foot's spheres.
  b.sound_heel = b.sound_ankle + Vec2(dims.heel_m.x(), -ankle_up + dims.foot_radius_m);
  b.sound_toe = b.sound_ankle + Vec2(dims.toe_m.x(), -ankle_up + dims.foot_radius_m);
  if (to_ankle.norm() > l1 + l2) {
    // A footprint beyond the straight leg's reach (the rig's hip rides higher than
    // a person's in double support, who lifts a heel or the toes): the leg
    // straight towards it and the foot from its ankle down to the footprint.
    b.sound_ankle = b.sound_knee + l2 * (b.sound_knee - hip).normalized();
    b.sound_heel = b.sound_ankle;
    b.sound_toe = pose.sound_foot_m + Vec2(0, dims.foot_radius_m);
  }
  return b;
}

}  // namespace mrknee::viz
