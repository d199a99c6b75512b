// Hinge-linkage variants over a gait (mrknee geometry): what stroke a linkage
// needs, the moment arm it gives, the braking torque the damper can apply
// through it, and whether it passes through a toggle (MODEL.md, "Hinge
// linkage"). Pure math like the rest of geometry/: the gait and the damper law
// come in as functions, so this folder needs neither gaits/ nor actuators/.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/geometry.h"

namespace mrknee::geometry {

// Knee flexion (deg) and its derivative with respect to gait phase p in [0, 1)
// (deg per cycle), as a gait's Fourier series gives them.
struct KneeAtPhase {
  double knee_deg, dknee_dphase_deg;
};
using KneeCurve = std::function<KneeAtPhase(double phase)>;
// Damper force (N, positive resisting lengthening) at coil current (A), piston
// displacement x (mm from the reference length) and lengthening rate v (mm/s):
// the seed's units (actuators/sigmoid.h).
using DamperLaw = std::function<double(double current_a, double x_mm, double v_mm_s)>;

struct VariantSpec {
  std::string name;
  LinkageParams linkage;
  double length_min_m, length_max_m, ref_length_m;  // the damper's stroke and x = 0
  double i_max_a;
};

struct GaitContext {
  KneeCurve knee;
  double cycle_s;
  DamperLaw law;
  int samples = 200;           // 0.5 % of the cycle, finer than the 1 % the gait data has
  double arm_step_deg = 0.5;   // moment-arm curve resolution
};

// One sample of the cycle. Braking torques are the knee torque F * d signed to
// oppose the knee's rotation: positive when the damper brakes it.
struct CyclePoint {
  double gait_pct, knee_deg, knee_rate_rad_s;
  double length_m, moment_arm_m, rate_m_s;
  double braking0_nm, braking_imax_nm;
};
struct ArmPoint {
  double knee_deg, length_m, moment_arm_m;
};

struct VariantReport {
  std::string name;
  std::vector<CyclePoint> cycle;
  std::vector<ArmPoint> arm;  // 0 to the gait's max flexion + 10 deg
  double length_min_m = 0, length_max_m = 0;          // over the gait
  double stroke_needed_m = 0, stroke_available_m = 0;
  double length_min_m_damper = 0, length_max_m_damper = 0;  // the damper's limits, from the spec
  bool fits = false;  // the gait's lengths inside [length_min, length_max]
  double knee_min_deg = 0, knee_max_deg = 0;          // the gait's range of motion
  double arm_10_m = 0, arm_30_m = 0, arm_60_m = 0;
  double max_braking0_nm = 0, max_braking_imax_nm = 0;
  std::optional<double> toggle_deg;  // the moment arm changes sign inside the range of motion
};

VariantReport analyzeVariant(const VariantSpec& v, const GaitContext& g);

// The first knee flexion in (lo, hi) where the moment arm changes sign (B, C and
// D in line: psi through 0 or 180 deg), to 1e-10 rad; none when it keeps its sign.
std::optional<double> toggleWithin(const Stations& s, double lo_rad, double hi_rad);

// A line for the user when the variant has a toggle or its stroke is short; "" otherwise.
std::string toggleWarning(const VariantReport& r);
std::string strokeWarning(const VariantReport& r);

}  // namespace mrknee::geometry
