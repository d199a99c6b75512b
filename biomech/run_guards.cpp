#include "biomech/run_guards.h"

#include <cmath>
#include <sstream>

#include "base/units.h"

namespace mrknee::biomech {

std::string nonFiniteState(const KneeModel& model, const SimTK::State& s, double current_a) {
  const double knee = model.kneeFlexion(s);
  if (std::isfinite(knee) && std::isfinite(model.kneeFlexionRate(s)) && std::isfinite(current_a)) return "";
  return "the state is not finite (knee " + std::to_string(knee * kDegPerRad) + " deg)";
}

std::string fallOf(const WalkRow& w, double fall_drop_m) {
  if (!(w.hip_y_m < w.hip_nominal_y_m - 2 * fall_drop_m)) return "";
  return "the body fell: the hip is " + std::to_string((w.hip_nominal_y_m - w.hip_y_m) * 1e3) +
         " mm below its path (twice walk.fall_drop_mm)";
}

std::string StrokeWatch::onSample(double t, double pct, double length_m, std::vector<StrokeEvent>& events) {
  const auto& dp = scenario_.damper;
  const char* limit = length_m < dp.length_min_m ? "min" : length_m > dp.length_max_m ? "max" : nullptr;
  if (!limit) {
    beyond_ = false;
    return "";
  }
  if (!beyond_) events.push_back({t, pct, length_m * 1e3, limit});
  beyond_ = true;
  if (scenario_.stroke_limit != StrokeLimit::Error) return "";
  std::ostringstream o;
  o << "damper length " << length_m * 1e3 << " mm is beyond its stroke limit (" << limit << ' '
    << (limit[1] == 'i' ? dp.length_min_m : dp.length_max_m) * 1e3 << " mm)";
  return o.str();
}

}  // namespace mrknee::biomech
