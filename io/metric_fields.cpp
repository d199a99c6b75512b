#include "io/metric_fields.h"

#include <algorithm>
#include <cmath>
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

namespace {
using Json = nlohmann::ordered_json;
using G = biomech::WalkSummary;
using Stride = biomech::StrideMetrics;

Json finite(double x) { return std::isfinite(x) ? Json(x) : Json(); }
Json absent() { return Json(Json::value_t::discarded); }

// A figure over the evaluated strides: null when none was evaluated (a fall in the warm-up).
using StrideFigure = double (*)(const G&);
WalkFigureField::Value overStrides(StrideFigure f) {
  return [f](const G& g) { return g.strides.empty() ? Json() : Json(f(g)); };
}
// The mean stride's, the SD over the strides', the largest of the strides'.
WalkFigureField::Value meanOf(double Stride::*field) {
  return [field](const G& g) { return g.strides.empty() ? Json() : Json(g.mean.*field); };
}
WalkFigureField::Value sdOf(double Stride::*field) {
  return [field](const G& g) { return g.strides.empty() ? Json() : Json(g.sd.*field); };
}
WalkFigureField::Value worstOf(double Stride::*field) {
  return [field](const G& g) {
    double x = 0;
    for (const auto& s : g.strides) x = std::max(x, s.*field);
    return g.strides.empty() ? Json() : Json(x);
  };
}
WalkFigureField::Value workOf(biomech::WorkChannel c) {
  return [c](const G& g) { return g.strides.empty() ? Json() : Json(g.mean.work_j[static_cast<int>(c)]); };
}
}  // namespace

const std::vector<SwingFigureField>& swingFigureFields() {
  using W = biomech::WalkMetrics;
  static const std::vector<SwingFigureField> fields{
      {"min_toe_clearance_mm", [](const W& w) { return finite(w.min_toe_clearance_mm); }},
      {"min_toe_clearance_pct", [](const W& w) { return Json(w.min_toe_clearance_pct); }},
      {"min_heel_clearance_mm", [](const W& w) { return finite(w.min_heel_clearance_mm); }},
      // The trips themselves; their count is the walk's trips column.
      {"trips",
       [](const W& w) {
         auto trips = Json::array();
         for (const auto& t : w.trips)
           trips.push_back({{"time_s", t.time_s}, {"gait_percent", t.gait_percent}, {"x_m", t.x_m}, {"where", t.where}});
         return trips;
       },
       false},
      {"heel_strike_knee_velocity_deg_s",
       [](const W& w) { return w.heel_struck ? Json(w.heel_strike_knee_velocity_deg_s) : Json(); }},
      {"peak_contact_force_N", [](const W& w) { return Json(w.peak_contact_force_n); }},
  };
  return fields;
}

// Stride means, but falls, trips and buckling summed over the strides, the worst
// slip, clearance, reaction and hyperextension, and how much the strides vary.
// The last two numbers: a column of results.csv, and its place among compare's.
const std::vector<WalkFigureField>& walkFigureFields() {
  static const std::vector<WalkFigureField> fields{
      {"strides_evaluated", [](const G& g) { return Json(g.strides.size()); }},
      {"body_weight_N", [](const G& g) { return Json(g.body_weight_n); }},
      {"falls", [](const G& g) { return Json(g.falls); }, true, 1},
      {"strides_completed", [](const G& g) { return Json(g.strides_completed); }, true, 4},
      {"fall_time_s", [](const G& g) { return g.fall() ? Json(g.fall()->time_s) : absent(); }},
      {"fall_cause", [](const G& g) { return g.fall() ? Json(biomech::kneeCauseName(g.fall()->cause)) : absent(); },
       false},
      {"buckling_events", [](const G& g) { return Json(g.mean.buckling_events); }, true, 3},
      {"trips", [](const G& g) { return Json(g.mean.trips); }, true, 2},
      // A column of the swing's already; the smallest of the strides', null without one.
      {"min_toe_clearance_mm",
       [](const G& g) {
         double m = INFINITY;
         for (const auto& s : g.strides) m = std::min(m, s.min_toe_clearance_mm);
         return finite(m);
       },
       false, 11},
      {"foot_slip_mm", worstOf(&Stride::foot_slip_mm), true, 12},
      {"grf_vertical_peak_bw", meanOf(&Stride::grf_first_peak_bw), true, 5},
      {"grf_vertical_peak_pct", meanOf(&Stride::grf_first_peak_pct), true, 6},
      {"grf_vertical_max_bw", worstOf(&Stride::grf_vertical_max_bw), true, 7},
      {"heel_strike_impact_bw", meanOf(&Stride::heel_strike_impact_bw), true, 8},
      {"heel_strike_knee_velocity_deg_s", meanOf(&Stride::heel_strike_knee_velocity_deg_s), false},  // the swing's column
      {"stance_peak_flexion_deg", meanOf(&Stride::stance_peak_flexion_deg), true, 9},
      {"stance_peak_flexion_pct", meanOf(&Stride::stance_peak_flexion_pct)},
      {"stance_pct", meanOf(&Stride::stance_pct), true, 10},
      // The realised speed (the hip's travel over the evaluated strides' time) and how
      // much the strides' durations vary (the rig gate's bounds: +-5 % and 2 %).
      {"speed_mps", meanOf(&Stride::speed_mps), true, 13},
      {"stride_time_sd_pct",
       overStrides([](const G& g) { return g.mean.stride_time_s > 0 ? 100 * g.sd.stride_time_s / g.mean.stride_time_s : 0.0; }),
       true, 14},
      {"hyperextension_deg", worstOf(&Stride::hyperextension_deg)},
      {"damper_work_per_stride_J", workOf(biomech::WorkChannel::Damper)},
      {"thigh_drive_work_per_stride_J", workOf(biomech::WorkChannel::ThighDrive)},
      {"compensation_work_j", meanOf(&Stride::compensation_work_j)},
      {"stride_rms_error_sd_deg", sdOf(&Stride::rms_error_deg)},
      {"stride_swing_rms_error_sd_deg", sdOf(&Stride::swing_rms_error_deg), true, 15},
  };
  return fields;
}

const WalkFigureField& walkFigureField(const std::string& name) {
  for (const WalkFigureField& f : walkFigureFields())
    if (name == f.name) return f;
  throw std::logic_error("walking figure " + name + " is not in io/metric_fields.cpp");
}

double walkFigure(const biomech::WalkSummary& g, const std::string& name) {
  const Json v = walkFigureField(name).value(g);
  return v.is_number() ? v.get<double>() : NAN;
}

std::vector<std::string> compareWalkColumns() {
  std::vector<const WalkFigureField*> chosen;
  for (const WalkFigureField& f : walkFigureFields())
    if (f.compare_column > 0) chosen.push_back(&f);
  std::sort(chosen.begin(), chosen.end(),
            [](const WalkFigureField* a, const WalkFigureField* b) { return a->compare_column < b->compare_column; });
  std::vector<std::string> names;
  for (const WalkFigureField* f : chosen) names.push_back(f->name);
  return names;
}

std::vector<std::string> metricColumns() {
  std::vector<std::string> c{"evaluated_cycles"};
  for (const MetricField& f : metricFields()) c.push_back(f.name);
  for (const SwingFigureField& f : swingFigureFields())
    if (f.column) c.push_back(f.name);
  for (const WalkFigureField& f : walkFigureFields())
    if (f.column) c.push_back(f.name);
  return c;
}

}  // namespace mrknee::io
