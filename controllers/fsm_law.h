// An open-loop finite-state machine of the Herr / Open Source Leg kind: each
// gait state holds a damping level, switched on knee angle, rate and gait phase.
// It tracks nothing; it is the baseline commercial knees start from.
#pragma once

#include "controllers/laws.h"

namespace mrknee::controllers {

enum class FsmState { StanceFlexion = 0, StanceExtension = 1, EarlySwing = 2, LateSwing = 3 };

struct FsmParams {
  // Damping levels (A). Stance resists buckling; early swing lets the knee flex
  // freely; late swing brakes the extension so the shank does not slam straight.
  double stance_flexion_a = 1.5, stance_extension_a = 0.8, early_swing_a = 0.1, late_swing_a = 0.6;
  double swing_start_pct = 60;           // toe-off (MODEL.md: near 60 %)
  double extension_rate_rad_s = 0.17;    // 10 deg/s of extension ends stance flexion
  double swing_min_flexion_rad = 0.35;   // late swing only after 20 deg of swing flexion
};

class FsmLaw : public ControlLaw {
 public:
  explicit FsmLaw(const FsmParams& p) : p_(p) {}
  ControlOutput compute(const Measurement& m, LawMemory& mem) const override;
  static FsmState next(const FsmParams& p, FsmState s, const Measurement& m, double last_pct);

 private:
  FsmParams p_;
};

}  // namespace mrknee::controllers
