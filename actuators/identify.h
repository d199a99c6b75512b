// Identification of a damper law from a test rig's record (time, displacement,
// velocity, current, force), as the seed did for its Table 4 and eq. 14-15:
//  1. per current level, the law's parameters at that current (Table 4's rows);
//  2. their current dependence: lines (or the saturating Fm) through the levels,
//     and the averages of the parameters the law holds constant (seed section 3.3);
//  3. all of them refined jointly over the whole record, started from 2.
// Every stage is nonlinear least squares on the force (least_squares.h), with
// standard errors from the Jacobian at the optimum.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "actuators/damper_law.h"
#include "actuators/damper_response.h"

namespace mrknee::actuators {

struct IdentifyOptions {
  DamperModel model = DamperModel::Sigmoid;
  CurrentDependence fm_dependence = CurrentDependence::Linear;  // sigmoid only
  // Rows whose currents differ by no more than this belong to one level.
  double current_tolerance_a = 0.01;
  // Start values and the parameters that are not fitted (Bingham's v_s;
  // Bouc-Wen's k0, gamma, beta, A, n; the coil and stroke keys).
  DamperParams start;
  // Also fit the shape in the joint stage: Bingham's v_s; Bouc-Wen's k0, gamma
  // and beta (A and n stay: A is redundant with them, identify.cpp).
  bool fit_shape = false;
  // Only stage 3, from `start` scaled to the record's force: for records whose
  // current varies continuously (no levels to fit one by one).
  bool joint_only = false;
  // The range of a fitted value, by its key below damper. (e.g. bouc_wen.k1_n_per_mm):
  // false when it has none. The fit keeps every value inside it (a value that
  // would leave it is held at the bound and the rest refitted, FittedValue::at_bound).
  std::function<bool(const std::string& key, double& lo, double& hi)> bounds;
};

struct FittedValue {
  std::string key;  // a scenario key below damper., e.g. sigmoid.a_s_per_mm; per level: the row's name
  double value = 0, std_error = 0;
  bool at_bound = false;  // held at its range's end: the data asked for a value outside it
};

struct LevelFit {
  double current_a = 0;
  size_t rows = 0;
  std::vector<FittedValue> values;
  double rms_n = 0, max_abs_n = 0;
  bool converged = false;
};

struct IdentifyResult {
  DamperParams damper;               // start, with every fitted value in place
  std::vector<LevelFit> levels;      // stage 1
  std::vector<FittedValue> lines;    // stage 2 (no errors: a summary of stage 1)
  std::vector<FittedValue> values;   // stage 3
  std::vector<double> fitted_force_n;
  double rms_n = 0, max_abs_n = 0;
  size_t worst_row = 0;
  bool converged = false;
};

// First rows of the runs of (nearly) constant current: the separate tests.
std::vector<size_t> currentSegments(const std::vector<double>& current_a, double tolerance_a);

// Throws std::invalid_argument when the record cannot fix the law (fewer than two
// current levels, or fewer rows in a level than the law has parameters; neither
// with joint_only).
IdentifyResult identifyDamper(const DamperMotion& motion, const std::vector<double>& force_n,
                              const IdentifyOptions& options);

}  // namespace mrknee::actuators
