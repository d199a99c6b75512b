// Walking scenarios the tests share.
#pragma once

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

}  // namespace mrknee::testing
