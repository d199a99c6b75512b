// Measured ground reactions (Camargo et al. 2021, level walking at 3 speeds):
// the feed-forward of the virtual sound leg when walking (GAIT_RIG.md).
#pragma once

#include <array>

namespace mrknee::biomech {

struct GrfCurve {
  const char* name;
  double speed_mps;
  const double* vertical_bw;  // 101 samples, gait percent 0..100 of that leg
  const double* ap_bw;        // + forward
};
const std::array<GrfCurve, 3>& camargoGrfCurves();

struct GrfSample {
  double vertical_bw, ap_bw;
};
// The reaction of one leg at gait phase p (0 = its heel strike, [0, 1)),
// interpolated linearly in phase and in speed between the measured speeds
// (held at the nearest curve outside them).
GrfSample measuredGrf(double speed_mps, double phase);
// The fraction of the stride the measured stance lasts (vertical reaction > 0).
double measuredStanceFraction(double speed_mps);

}  // namespace mrknee::biomech
