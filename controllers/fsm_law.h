// An open-loop finite-state machine of the Herr / Open Source Leg kind: each
// gait state holds a damping level, switched on knee angle, rate and gait phase.
// It tracks nothing; it is the baseline commercial knees start from.
//
// On the bench (Measurement::has_load false) it is the phase-based machine of
// FsmState. Walking, with a pylon load sensor (load_sensor.h), it is the
// stance-aware machine of WalkFsmState, switched on the load, the centre of
// pressure, and the knee's angle and rate (GAIT_RIG.md, "Stance control in the
// field"). Both keep their state in LawMemory::fsm_state, with disjoint values.
#pragma once

#include "controllers/laws.h"

namespace mrknee::controllers {

enum class FsmState { StanceFlexion = 0, StanceExtension = 1, EarlySwing = 2, LateSwing = 3 };

// The walking machine's states, 4..8 so that they never alias the bench's 0..3
// (a fsm_state outside 4..8 on a walking sample means "not started").
enum class WalkFsmState { StanceFlexion = 4, StanceExtension = 5, PreSwing = 6, SwingFlexion = 7, SwingExtension = 8 };

// "stance_flexion", "stance_extension", "pre_swing", "swing_flexion", "swing_extension".
const char* walkFsmStateName(WalkFsmState s);

// The walking machine's parameters. Loads are in body weights of
// Measurement::body_weight_n. The currents are first guesses, to be tuned in
// the whole-cycle walking simulation: the seed's damper gives at most about
// 142 N, 6 N m, at 2 A (GAIT_RIG.md), so in stance the current matters little,
// while in swing it decides the gait: too much in swing flexion stops the knee
// flexing (toe trip), a constant 2 A brakes the swing's extension, lands the
// knee at 55 deg and buckles it (GAIT_RIG.md's prototype).
inline constexpr double kFsmDeg = 3.14159265358979323846 / 180;

struct FsmWalkParams {
  // Stance flexion: high damping resists buckling (Herr and Wilkenfeld 2003,
  // Industrial Robot 30:42, the MIT MR knee; the Rheo / C-Leg class): the
  // damper's full 2 A (i_max, the seed's Table 4).
  double stance_flexion_a = 2.0;
  // Stance extension: moderate, so the knee reaches the extension stop without
  // slamming; the bench machine's 0.8 A.
  double stance_extension_a = 0.8;
  // Pre-swing: released for knee flexion before toe-off (Herr and Wilkenfeld 2003).
  double pre_swing_a = 0.0;
  // Swing flexion: low, as the bench's early swing (0.1 A); the prototype at
  // 0 A cleared the ground by 15 mm (GAIT_RIG.md).
  double swing_flexion_a = 0.1;
  // Swing extension: brakes terminal extension, well below the 2 A that buckles
  // at landing; between the bench's 0.1 and 0.6 A.
  double swing_extension_a = 0.4;
  // Heel strike, swing -> stance flexion: the load rises past 0.4 BW, Open
  // Source Leg's late swing -> early stance (LOAD_ESTANCE in
  // neurobionics/opensourceleg examples/fsm_walking_python_controller.py).
  double heel_strike_bw = 0.4;
  // Stance -> pre-swing on unloading: below 0.15 BW, OSL's late stance -> early
  // swing (LOAD_ESWING, same file).
  double pre_swing_bw = 0.15;
  // Pre-swing -> swing flexion: below 0.05 BW, LegSim's stance/swing switch
  // (Driessen et al. 2023, Wearable Technologies, doi 10.1017/wtc.2023.6, at 200 Hz).
  double toe_off_bw = 0.05;
  // Stance -> pre-swing on toe loading: the centre of pressure
  // d = -pylon_moment / axial past 0.09 m forward, about two thirds of the way
  // to the toe sphere at +0.16 m (load_sensor.h's heel_off_cop_m), while the load
  // is at least 0.25 BW, OSL's early -> late stance load (LOAD_LSTANCE), below
  // which the CoP estimate is not trusted.
  double heel_off_cop_m = 0.09;
  double cop_min_load_bw = 0.25;
  // Stance flexion -> stance extension: 10 deg/s of extension, as the bench
  // machine (whose 0.17 rad/s is 9.74 deg/s; here exactly 10).
  double extension_rate_rad_s = 10 * kFsmDeg;
  // Swing flexion -> swing extension: the knee extends after a peak of at least
  // 20 deg, as the bench machine's late swing (swing peaks are near 60 deg).
  double swing_min_flexion_rad = 20 * kFsmDeg;
};

struct FsmParams {
  // Damping levels (A). Stance resists buckling; early swing lets the knee flex
  // freely; late swing brakes the extension so the shank does not slam straight.
  double stance_flexion_a = 1.5, stance_extension_a = 0.8, early_swing_a = 0.1, late_swing_a = 0.6;
  double swing_start_pct = 60;           // toe-off (MODEL.md: near 60 %)
  double extension_rate_rad_s = 0.17;    // 10 deg/s of extension ends stance flexion
  double swing_min_flexion_rad = 0.35;   // late swing only after 20 deg of swing flexion
  FsmWalkParams walk;                    // with a pylon load sensor (walking)
};

class FsmLaw : public ControlLaw {
 public:
  explicit FsmLaw(const FsmParams& p) : p_(p) {}
  ControlOutput compute(const Measurement& m, LawMemory& mem) const override;
  // The bench machine's transition (m.has_load false).
  static FsmState next(const FsmParams& p, FsmState s, const Measurement& m, double last_pct);
  // The walking machine's first state: stance flexion when loaded, else swing
  // extension (a walk starts at heel strike, 0 %, where the swing ends).
  static WalkFsmState firstWalk(const FsmWalkParams& p, const Measurement& m);
  // The walking machine's transition; peak_flexion_rad is the largest flexion
  // seen in state s (LawMemory::fsm_peak_flexion_rad, this sample included).
  static WalkFsmState nextWalk(const FsmWalkParams& p, WalkFsmState s, const Measurement& m, double peak_flexion_rad);
  static double walkCurrent(const FsmWalkParams& p, WalkFsmState s);

 private:
  ControlOutput computeWalk(const Measurement& m, LawMemory& mem) const;
  FsmParams p_;
};

}  // namespace mrknee::controllers
