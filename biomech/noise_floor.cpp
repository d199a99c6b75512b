#include "biomech/noise_floor.h"

#include <cmath>

namespace mrknee::biomech {

namespace {
struct MetricField {
  const char* name;
  double Metrics::*field;
  double resolution;
};
const std::vector<MetricField>& metricFields() {
  static const std::vector<MetricField> f{
      {"max_pos_error_deg", &Metrics::max_pos_error_deg, 1e-3},
      {"max_neg_error_deg", &Metrics::max_neg_error_deg, 1e-3},
      {"rms_error_deg", &Metrics::rms_error_deg, 1e-3},
      {"swing_max_pos_error_deg", &Metrics::swing_max_pos_error_deg, 1e-3},
      {"swing_max_neg_error_deg", &Metrics::swing_max_neg_error_deg, 1e-3},
      {"swing_rms_error_deg", &Metrics::swing_rms_error_deg, 1e-3},
      {"error_at_14pct_deg", &Metrics::error_at_14pct_deg, 1e-3},
      {"error_at_62pct_deg", &Metrics::error_at_62pct_deg, 1e-3},
      {"error_at_77pct_deg", &Metrics::error_at_77pct_deg, 1e-3},
      {"peak_knee_flexion_deg", &Metrics::peak_knee_flexion_deg, 1e-3},
      {"peak_knee_flexion_pct", &Metrics::peak_knee_flexion_pct, 0.1},  // one sample at 1 kHz
      {"damper_length_min_mm", &Metrics::damper_length_min_mm, 1e-3},
      {"damper_length_max_mm", &Metrics::damper_length_max_mm, 1e-3},
      {"peak_damper_force_N", &Metrics::peak_damper_force_n, 1e-3},
      {"electrical_energy_per_cycle_J", &Metrics::electrical_energy_per_cycle_j, 1e-3},
      {"saturated_fraction", &Metrics::saturated_fraction, 1e-3},  // one sample in 1000
      {"current_cmd_tv_per_cycle_A", &Metrics::current_cmd_tv_per_cycle_a, 1e-3},
      {"desired_torque_tv_per_cycle_Nm", &Metrics::desired_torque_tv_per_cycle_nm, 1e-3}};
  return f;
}
}  // namespace

MetricNoiseFloor metricNoiseFloor(const Scenario& base) {
  std::vector<Metrics> ens;
  for (double acc : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10}) {
    Scenario s = base;
    s.sim.integrator = IntegratorKind::RkMerson;
    s.sim.accuracy = acc;
    ens.push_back(run(s).metrics);
  }
  for (double off_deg : {1e-6, 1e-5, 1e-4, 3e-4, 1e-3})
    for (double sign : {-1.0, 1.0}) {
      Scenario s = base;
      s.sim.integrator = IntegratorKind::RkMerson;
      s.sim.accuracy = 1e-8;
      s.initial_knee_offset_rad = base.initial_knee_offset_rad + sign * off_deg * M_PI / 180;
      ens.push_back(run(s).metrics);
    }
  return noiseFloorOf(ens);
}

MetricNoiseFloor metricNoiseFloorOfStarts(const Scenario& base) {
  std::vector<Metrics> ens{run(base).metrics};
  for (double off_deg : {1e-6, 1e-5, 1e-4, 1e-3})
    for (double sign : {-1.0, 1.0}) {
      Scenario s = base;
      s.initial_knee_offset_rad = base.initial_knee_offset_rad + sign * off_deg * M_PI / 180;
      ens.push_back(run(s).metrics);
    }
  return noiseFloorOf(ens);
}

MetricNoiseFloor noiseFloorOf(const std::vector<Metrics>& ens) {
  MetricNoiseFloor nf;
  nf.members = static_cast<int>(ens.size());
  for (const MetricField& m : metricFields()) {
    double sum = 0, sq = 0;
    for (const Metrics& e : ens) sum += e.*m.field;
    const double mean = sum / nf.members;
    for (const Metrics& e : ens) sq += (e.*m.field - mean) * (e.*m.field - mean);
    nf.names.push_back(m.name);
    nf.mean.push_back(mean);
    nf.sd.push_back(std::max(std::sqrt(sq / (nf.members - 1)), m.resolution));
  }
  return nf;
}

MetricZ worstMetricZ(const MetricNoiseFloor& nf, const Metrics& m) {
  MetricZ worst;
  for (size_t i = 0; i < metricFields().size() && i < nf.mean.size(); ++i) {
    const double z = std::abs(m.*metricFields()[i].field - nf.mean[i]) / nf.sd[i];
    if (!(z <= worst.z)) worst = {z, nf.names[i]};  // a NaN is the worst
  }
  return worst;
}

}  // namespace mrknee::biomech
