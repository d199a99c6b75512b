#include "biomech/stance_grf.h"

#include <algorithm>
#include <cmath>

#include "biomech/grf_data.h"

namespace mrknee::biomech {

StanceGrfRms stanceGrfRms(const std::vector<double>& t, const std::vector<double>& fy, const std::vector<double>& fx,
                          double speed_mps) {
  const size_t n = std::min({t.size(), fy.size(), fx.size()});
  if (n < 2 || !(t[n - 1] > t[0])) return {};
  // 101 points: the data's own 1 % grid (grf_data.cpp), here over the stance.
  constexpr int kPoints = 101;
  const double measured_stance = measuredStanceFraction(speed_mps), duration = t[n - 1] - t[0];
  double sy = 0, sx = 0;
  size_t i = 0;  // t[i] <= at < t[i + 1]
  for (int p = 0; p < kPoints; ++p) {
    const double s = p / (kPoints - 1.0), at = t[0] + s * duration;
    while (i + 2 < n && t[i + 1] <= at) ++i;
    const double dt = t[i + 1] - t[i];
    const double u = dt > 0 ? std::clamp((at - t[i]) / dt, 0.0, 1.0) : 0.0;
    const GrfSample m = measuredGrf(speed_mps, s * measured_stance);
    const double dy = fy[i] + (fy[i + 1] - fy[i]) * u - m.vertical_bw;
    const double dx = fx[i] + (fx[i + 1] - fx[i]) * u - m.ap_bw;
    sy += dy * dy, sx += dx * dx;
  }
  return {std::sqrt(sy / kPoints), std::sqrt(sx / kPoints)};
}

}  // namespace mrknee::biomech
