#include "io/metric_fields.h"

#include <stdexcept>

namespace mrknee::io {

const std::vector<MetricField>& metricFields() {
  using M = biomech::Metrics;
  static const std::vector<MetricField> fields{
      {"eval_start_s", &M::eval_start_s},
      {"eval_end_s", &M::eval_end_s},
      {"max_pos_error_deg", &M::max_pos_error_deg},
      {"max_neg_error_deg", &M::max_neg_error_deg},
      {"rms_error_deg", &M::rms_error_deg},
      {"swing_max_pos_error_deg", &M::swing_max_pos_error_deg},
      {"swing_max_neg_error_deg", &M::swing_max_neg_error_deg},
      {"swing_rms_error_deg", &M::swing_rms_error_deg},
      {"error_at_14pct_deg", &M::error_at_14pct_deg},
      {"error_at_62pct_deg", &M::error_at_62pct_deg},
      {"error_at_77pct_deg", &M::error_at_77pct_deg},
      {"peak_knee_flexion_deg", &M::peak_knee_flexion_deg},
      {"peak_knee_flexion_pct", &M::peak_knee_flexion_pct},
      {"damper_length_min_mm", &M::damper_length_min_mm},
      {"damper_length_max_mm", &M::damper_length_max_mm},
      {"peak_damper_force_N", &M::peak_damper_force_n},
      {"electrical_energy_J", &M::electrical_energy_j},
      {"electrical_energy_per_cycle_J", &M::electrical_energy_per_cycle_j},
      {"saturated_fraction", &M::saturated_fraction},
      {"current_cmd_tv_per_cycle_A", &M::current_cmd_tv_per_cycle_a},
      {"desired_torque_tv_per_cycle_Nm", &M::desired_torque_tv_per_cycle_nm},
  };
  return fields;
}

const MetricField& metricField(const std::string& name) {
  for (const MetricField& f : metricFields())
    if (name == f.name) return f;
  throw std::logic_error("metric " + name + " is not in io/metric_fields.cpp");
}

}  // namespace mrknee::io
