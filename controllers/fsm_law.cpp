#include "controllers/fsm_law.h"

#include <algorithm>

#include "controllers/load_sensor.h"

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

const char* walkFsmStateName(WalkFsmState s) {
  switch (s) {
    case WalkFsmState::StanceFlexion: return "stance_flexion";
    case WalkFsmState::StanceExtension: return "stance_extension";
    case WalkFsmState::PreSwing: return "pre_swing";
    case WalkFsmState::SwingFlexion: return "swing_flexion";
    case WalkFsmState::SwingExtension: return "swing_extension";
  }
  return "";
}

namespace {
// The axial load in body weights; a knee configured without a body weight
// never sees itself loaded.
double loadBw(const Measurement& m) { return m.body_weight_n > 0 ? m.pylon_axial_n / m.body_weight_n : 0.0; }

bool isWalkState(int s) {
  return s >= static_cast<int>(WalkFsmState::StanceFlexion) && s <= static_cast<int>(WalkFsmState::SwingExtension);
}
}  // namespace

WalkFsmState FsmLaw::firstWalk(const FsmWalkParams& p, const Measurement& m) {
  return loadBw(m) > p.heel_strike_bw ? WalkFsmState::StanceFlexion : WalkFsmState::SwingExtension;
}

WalkFsmState FsmLaw::nextWalk(const FsmWalkParams& p, WalkFsmState s, const Measurement& m, double peak_flexion_rad) {
  const double load = loadBw(m);
  // Toe loading: the centre of pressure forward under a load that makes it trustworthy.
  const bool heel_off = load >= p.cop_min_load_bw && copEstimate(m.pylon_axial_n, m.pylon_moment_nm) >= p.heel_off_cop_m;
  const bool unloading = load < p.pre_swing_bw;
  switch (s) {
    case WalkFsmState::StanceFlexion:
      if (heel_off || unloading) return WalkFsmState::PreSwing;
      if (m.knee_d < -p.extension_rate_rad_s) return WalkFsmState::StanceExtension;
      return s;
    case WalkFsmState::StanceExtension:
      return (heel_off || unloading) ? WalkFsmState::PreSwing : s;
    case WalkFsmState::PreSwing:
      // No way back to stance: pre-swing is entered at up to a body weight, so a
      // load threshold would bounce; only the foot leaving the ground ends it.
      return load < p.toe_off_bw ? WalkFsmState::SwingFlexion : s;
    case WalkFsmState::SwingFlexion:
      // Landing before the knee has flexed enough (a short step, a stumble) still
      // gets stance damping: a loaded knee must not be left soft.
      if (load > p.heel_strike_bw) return WalkFsmState::StanceFlexion;
      return (m.knee_d < 0 && peak_flexion_rad >= p.swing_min_flexion_rad) ? WalkFsmState::SwingExtension : s;
    case WalkFsmState::SwingExtension:
      return load > p.heel_strike_bw ? WalkFsmState::StanceFlexion : s;
  }
  return s;
}

double FsmLaw::walkCurrent(const FsmWalkParams& p, WalkFsmState s) {
  switch (s) {
    case WalkFsmState::StanceFlexion: return p.stance_flexion_a;
    case WalkFsmState::StanceExtension: return p.stance_extension_a;
    case WalkFsmState::PreSwing: return p.pre_swing_a;
    case WalkFsmState::SwingFlexion: return p.swing_flexion_a;
    case WalkFsmState::SwingExtension: return p.swing_extension_a;
  }
  return 0.0;
}

ControlOutput FsmLaw::computeWalk(const Measurement& m, LawMemory& mem) const {
  WalkFsmState s;
  if (!isWalkState(mem.fsm_state)) {
    s = firstWalk(p_.walk, m);
    mem.fsm_peak_flexion_rad = m.knee_rad;
  } else {
    const WalkFsmState was = static_cast<WalkFsmState>(mem.fsm_state);
    const double peak = std::max(mem.fsm_peak_flexion_rad, m.knee_rad);
    s = nextWalk(p_.walk, was, m, peak);
    // The peak is of the current state: a new state starts it afresh.
    mem.fsm_peak_flexion_rad = s == was ? peak : m.knee_rad;
  }
  mem.fsm_state = static_cast<int>(s);
  mem.last_gait_percent = m.gait_percent;
  ControlOutput out;
  out.current_cmd_a = walkCurrent(p_.walk, s);
  return out;
}

ControlOutput FsmLaw::compute(const Measurement& m, LawMemory& mem) const {
  if (m.has_load) return computeWalk(m, mem);
  // The bench: unchanged, so bench runs stay byte-identical.
  const FsmState s = next(p_, static_cast<FsmState>(mem.fsm_state), m, mem.last_gait_percent);
  mem.fsm_state = static_cast<int>(s);
  mem.last_gait_percent = m.gait_percent;
  ControlOutput out;
  const double levels[4] = {p_.stance_flexion_a, p_.stance_extension_a, p_.early_swing_a, p_.late_swing_a};
  out.current_cmd_a = levels[static_cast<int>(s)];
  return out;
}

}  // namespace mrknee::controllers
