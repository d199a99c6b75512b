// Walking scenarios the tests share.
#pragma once

#include <algorithm>
#include <cmath>

#include "biomech/run.h"
#include "biomech/scenario.h"

namespace mrknee::testing {

// Whole-cycle walking on the gait library's kinematics at a speed (0.80 and
// 1.80 m/s lie just outside the data, 0.862 to 1.792 m/s: clamped).
inline biomech::Scenario libraryWalk(double speed_mps) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  s.gait.source = "library";
  s.gait.speed_mps = speed_mps;
  s.gait.extrapolate = true;
  return s;
}

// The largest work of any ledger channel in a stride: the scale of the energy
// balance's tolerance (its residual under 1e-3 of this at sim.accuracy 1e-6).
inline double largestWork(const biomech::StrideMetrics& st) {
  double largest = 0;
  for (double w : st.work_j) largest = std::max(largest, std::abs(w));
  return largest;
}

}  // namespace mrknee::testing
