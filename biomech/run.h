// Running a scenario: build the system, integrate, record every controller
// sample, and compute the metrics over the evaluated cycles.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "actuators/bpnn.h"

#include "biomech/scenario.h"

namespace mrknee::biomech {

// One controller sample, in the units of timeseries.csv (ARCHITECTURE.md).
struct SampleRow {
  double time_s, gait_percent, thigh_deg, shank_deg, knee_deg, knee_ref_deg, error_deg;
  double current_cmd_a, current_a, damper_length_mm, damper_velocity_mm_s, damper_force_n;
  double knee_torque_nm, desired_torque_nm;
  double sliding_surface;  // S of sliding-mode laws (rad/s), NaN for the others
  bool saturated;
};

struct StrokeEvent {
  double time_s, gait_percent, length_mm;
  std::string limit;  // "min" or "max"
};

struct Metrics {
  double max_pos_error_deg, max_neg_error_deg, rms_error_deg;
  double peak_knee_flexion_deg, peak_knee_flexion_pct;
  double damper_length_min_mm, damper_length_max_mm, peak_damper_force_n;
  double electrical_energy_j, electrical_energy_per_cycle_j, saturated_fraction;
  // Chattering: total variation of the commanded current, per evaluated cycle.
  double current_cmd_tv_per_cycle_a;
  double desired_torque_tv_per_cycle_nm;  // the same of the wanted torque (0 for laws that want none)
  // Error at the seed's checkpoints (Fig. 21: 14 %, 62 % and 77 % of the cycle).
  double error_at_14pct_deg, error_at_62pct_deg, error_at_77pct_deg;
  // The same over the swing phase alone (toe-off to heel strike), the phase the
  // seed's bench tracks: on a bench with the hip fixed and no ground, the brake
  // cannot produce stance flexion, so stance errors say little about control.
  double swing_max_pos_error_deg, swing_max_neg_error_deg, swing_rms_error_deg;
  double eval_start_s, eval_end_s;
};

struct TripEvent {
  double time_s, gait_percent, x_m;
  std::string where;  // heel or toe
};

// Walking only: the foot against the terrain, over the evaluated strides.
struct WalkMetrics {
  double min_toe_clearance_mm = INFINITY, min_toe_clearance_pct = 0, min_toe_clearance_x_m = 0;
  double min_heel_clearance_mm = INFINITY;  // the rigid foot's heel can pass lower than its toe
  std::vector<TripEvent> trips;
  double heel_strike_knee_velocity_deg_s = 0;  // knee flexion rate at the last evaluated heel strike
  double peak_contact_force_n = 0;             // largest ground force within walk.after_heel_strike_s of it
  double heel_strike_x_m = 0, heel_strike_ground_y_m = 0, heel_strike_time_s = 0;
  double heel_strike_heel_y_m = 0;  // the heel sphere's centre at the first contact
  bool heel_struck = false;
};

struct RunResult {
  std::vector<SampleRow> rows;
  std::vector<StrokeEvent> stroke_events;
  Metrics metrics{};
  bool complete = true;
  std::string failure;  // why the run stopped early
  double simulated_s = 0, wall_s = 0;
  long long integrator_steps = 0, realizations = 0, step_failures = 0;  // where the time goes
  std::optional<actuators::BpnnReport> bpnn;
  std::optional<WalkMetrics> walk;  // the network's errors when controller.inverse is bpnn
  double realtimeFactor() const { return wall_s > 0 ? simulated_s / wall_s : 0; }
};

// Runs the scenario (validated first). A failing simulation comes back with
// complete = false and the rows up to the failure; bad input throws InputError.
RunResult run(const Scenario& scenario);

Metrics computeMetrics(const Scenario& scenario, const std::vector<SampleRow>& rows);

}  // namespace mrknee::biomech
