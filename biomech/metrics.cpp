#include <algorithm>
#include <cmath>

#include "biomech/run.h"

namespace mrknee::biomech {

Metrics computeMetrics(const Scenario& s, const std::vector<SampleRow>& rows) {
  Metrics m{};
  const EvaluationWindow window = evaluationWindow(s);
  m.eval_end_s = window.end_s;
  m.eval_start_s = window.start_s;
  // Half a sample of slack so a sample at the boundary counts once.
  const double slack = 0.5 / s.controller.rate_hz;
  m.max_pos_error_deg = -INFINITY;
  m.max_neg_error_deg = INFINITY;
  m.damper_length_min_mm = INFINITY;
  m.damper_length_max_mm = -INFINITY;
  m.peak_knee_flexion_deg = -INFINITY;
  m.swing_max_pos_error_deg = -INFINITY;
  m.swing_max_neg_error_deg = INFINITY;
  double sq = 0, swing_sq = 0, energy = 0, tv = 0, tv_torque = 0;
  size_t n = 0, swing_n = 0, saturated = 0;
  const SampleRow* prev = nullptr;
  // The seed's checkpoints: the sample nearest each gait percent in the last cycle.
  const double checkpoints[3] = {14, 62, 77};
  double best_gap[3] = {INFINITY, INFINITY, INFINITY};
  double* at[3] = {&m.error_at_14pct_deg, &m.error_at_62pct_deg, &m.error_at_77pct_deg};
  const double last_start = m.eval_end_s - s.gait.cycle_s;
  for (const SampleRow& r : rows) {
    if (r.time_s < m.eval_start_s - slack || r.time_s > m.eval_end_s + slack) continue;
    const bool last_cycle_point = r.time_s < m.eval_end_s - slack;  // 100 % is the next cycle's 0 %
    if (last_cycle_point) {
      ++n;
      sq += r.error_deg * r.error_deg;
      saturated += r.saturated;
    }
    if (r.gait_percent >= s.gait.toe_off_pct && last_cycle_point) {
      ++swing_n;
      swing_sq += r.error_deg * r.error_deg;
      m.swing_max_pos_error_deg = std::max(m.swing_max_pos_error_deg, r.error_deg);
      m.swing_max_neg_error_deg = std::min(m.swing_max_neg_error_deg, r.error_deg);
    }
    m.max_pos_error_deg = std::max(m.max_pos_error_deg, r.error_deg);
    m.max_neg_error_deg = std::min(m.max_neg_error_deg, r.error_deg);
    if (r.knee_deg > m.peak_knee_flexion_deg) {
      m.peak_knee_flexion_deg = r.knee_deg;
      m.peak_knee_flexion_pct = r.gait_percent;
    }
    m.damper_length_min_mm = std::min(m.damper_length_min_mm, r.damper_length_mm);
    m.damper_length_max_mm = std::max(m.damper_length_max_mm, r.damper_length_mm);
    m.peak_damper_force_n = std::max(m.peak_damper_force_n, std::abs(r.damper_force_n));
    if (prev) {
      tv += std::abs(r.current_cmd_a - prev->current_cmd_a);
      if (!std::isnan(r.desired_torque_nm) && !std::isnan(prev->desired_torque_nm))
        tv_torque += std::abs(r.desired_torque_nm - prev->desired_torque_nm);
      // Trapezoid rule for the coil's I^2 R.
      const double p0 = prev->current_a * prev->current_a, p1 = r.current_a * r.current_a;
      energy += 0.5 * (p0 + p1) * s.damper.coil_resistance_ohm * (r.time_s - prev->time_s);
    }
    prev = &r;
    if (r.time_s >= last_start - slack && last_cycle_point) {
      for (int k = 0; k < 3; ++k) {
        const double gap = std::abs(r.gait_percent - checkpoints[k]);
        if (gap < best_gap[k]) {
          best_gap[k] = gap;
          *at[k] = r.error_deg;
        }
      }
    }
  }
  m.rms_error_deg = n ? std::sqrt(sq / n) : 0;
  m.swing_rms_error_deg = swing_n ? std::sqrt(swing_sq / swing_n) : 0;
  m.saturated_fraction = n ? static_cast<double>(saturated) / n : 0;
  m.electrical_energy_j = energy;
  m.current_cmd_tv_per_cycle_a = tv / s.sim.eval_cycles;
  m.desired_torque_tv_per_cycle_nm = tv_torque / s.sim.eval_cycles;
  m.electrical_energy_per_cycle_j = energy / s.sim.eval_cycles;
  return m;
}

}  // namespace mrknee::biomech
