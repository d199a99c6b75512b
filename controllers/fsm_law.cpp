#include "controllers/fsm_law.h"

namespace mrknee::controllers {

FsmState FsmLaw::next(const FsmParams& p, FsmState s, const Measurement& m, double last_pct) {
  // A new cycle (the gait clock wrapped): heel strike starts stance flexion.
  if (m.gait_percent < last_pct) return FsmState::StanceFlexion;
  switch (s) {
    case FsmState::StanceFlexion:
      if (m.gait_percent >= p.swing_start_pct) return FsmState::EarlySwing;
      if (m.knee_d < -p.extension_rate_rad_s) return FsmState::StanceExtension;
      return s;
    case FsmState::StanceExtension:
      return m.gait_percent >= p.swing_start_pct ? FsmState::EarlySwing : s;
    case FsmState::EarlySwing:
      // Past the swing's peak flexion: the knee starts to extend.
      return (m.knee_d < 0 && m.knee_rad > p.swing_min_flexion_rad) ? FsmState::LateSwing : s;
    case FsmState::LateSwing:
      return s;
  }
  return s;
}

ControlOutput FsmLaw::compute(const Measurement& m, LawMemory& mem) const {
  const FsmState s = next(p_, static_cast<FsmState>(mem.fsm_state), m, mem.last_gait_percent);
  mem.fsm_state = static_cast<int>(s);
  mem.last_gait_percent = m.gait_percent;
  ControlOutput out;
  const double levels[4] = {p_.stance_flexion_a, p_.stance_extension_a, p_.early_swing_a, p_.late_swing_a};
  out.current_cmd_a = levels[static_cast<int>(s)];
  return out;
}

}  // namespace mrknee::controllers
