// The passivity bound: the held command schedule, within [0, Imax] at the
// controller's rate, that minimises the tracking cost of the bench scenario on
// the plant's own dynamics, with perfect knowledge and perfect preview. No
// controller on this damper and this geometry can track better under the same
// cost, up to the optimiser's local optimum: the bound is the best of several
// starts (one of them the best shipped controller's own schedule), and says so.
//
// The optimiser's plant is bound/plant.h; the bound's trajectory and metrics are
// those of the schedule replayed open-loop through the Simbody model (run() with
// a ScheduleLaw), and the replay's distance from the optimiser's trajectory is
// reported, so that the bound is a property of the simulator's plant.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "biomech/run.h"
#include "biomech/scenario.h"
#include "bound/ipopt_solve.h"

namespace mrknee::bound {

// The cost's weights per sample (deg^2 s per deg^2 of error), from the scenario:
// dt on the evaluated cycles' samples (as computeMetrics selects them), times
// bound.stance_weight before gait.toe_off_pct; 0 elsewhere.
std::vector<double> sampleWeights(const biomech::Scenario& resolved, const std::vector<double>& gait_percent);

// The same cost of a recorded run: its knee errors and its commanded schedule.
double costOfRun(const biomech::Scenario& resolved, const biomech::RunResult& run);
// The commands a run held (currents, or torques for the ideal actuator; NaN as 0).
std::vector<double> scheduleOfRun(const biomech::Scenario& resolved, const biomech::RunResult& run);

struct ControllerRun {
  std::string type;
  biomech::RunResult run;
  double cost = 0;  // INFINITY when the run did not complete
};

struct StartReport {
  std::string name;
  double start_cost = 0;
  SolveReport solve;  // its controls cleared (the best's are BoundResult::controls)
};

struct GradientCheck {
  int components = 0;
  double max_abs_error = 0, max_rel_error = 0;  // objective gradient and defect Jacobian against central differences
};

struct BoundResult {
  biomech::Scenario scenario;  // resolved
  std::vector<double> controls;
  double cost = 0;             // along the optimiser's plant
  std::vector<StartReport> starts;
  std::vector<ControllerRun> controllers;  // every shipped controller on the same scenario
  biomech::RunResult replay;   // the schedule through the Simbody plant
  double replay_cost = 0;      // the cost of the replay (the bound as the simulator measures it)
  double replay_max_deviation_deg = 0;  // |knee(replay) - knee(optimiser)|, largest over the horizon
  std::vector<double> optimiser_knee_deg;
  GradientCheck gradient;
  // bound.periodic: how far the horizon's end is from the orbit's start (shank angle and rate).
  double periodicity_gap_deg = 0, periodicity_gap_deg_s = 0;
  int segments = 0, variables = 0, constraints = 0;
  double seconds = 0;
  // Whether the start the bound took ended where IPOPT's convergence test holds
  // (solved, or solved to its acceptable level; also when its start, no worse,
  // was kept in place of the solution). When it stopped at the
  // iteration limit the bound is a schedule no better than found so far, not a
  // local optimum (issue 25, item 11): bound.max_iterations takes it further.
  bool converged = false;
  std::string best_start;  // the name of the start the bound took
};

// A command within this fraction of the command range of a limit (0 or Imax;
// +/- bound.torque_limit_nm) is at it: IPOPT's interior point ends strictly
// inside its bounds (by about its tolerance, scaled), never on them, so an
// exact comparison would call a bang-bang schedule unsaturated (issue 25, item 13).
constexpr double kAtLimitFraction = 1e-3;
// Whether command c is at a limit of [lower, upper] within kAtLimitFraction of
// its width (never, for an unbounded side: |limit| >= 1e19, IPOPT's "none").
bool atLimit(double c, double lower, double upper);
// A schedule's replay: the schedule law wants no torque, so run() marks no
// sample saturated; here a sample is saturated when its command is atLimit of
// [lower, upper], the box the optimiser kept it in, and metrics'
// saturated_fraction counts them over computeMetrics' window.
void markSaturatedSamples(const biomech::Scenario& resolved, biomech::RunResult& replay, double lower, double upper);

using BoundProgress = std::function<void(const std::string& line)>;

// Checks what the bound can take (InputError naming the key: bench mode, a
// sigmoid or Bingham damper, ...). `extra_starts`: further schedules to start
// from (e.g. the optimum of a smaller Imax), tried after the built-in ones.
BoundResult computeBound(const biomech::Scenario& resolved, const BoundProgress& progress = {},
                         const std::vector<std::vector<double>>& extra_starts = {});

// Central differences of the objective and the defects at v, for `count`
// random components (seeded); exact against difference, the worst of them.
class ShootingProblem;
GradientCheck checkGradient(const ShootingProblem& problem, const std::vector<double>& v, int count, unsigned seed,
                            double step = 1e-4);

// The controllers `compare` and the bound rank (the shipped laws).
const std::vector<std::string>& shippedControllers();

}  // namespace mrknee::bound
