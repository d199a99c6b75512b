// What ends a run early, checked at each controller sample (run.cpp, Recorder):
// a state that is not finite, a body that has fallen, and the damper beyond its
// stroke (each excursion recorded; with stroke_limit error, the end of the run).
// Each says "" or what happened, which the recorder prefixes with the time.
#pragma once

#include <string>
#include <vector>

#include "biomech/knee_model.h"
#include "biomech/run.h"

namespace mrknee::biomech {

// The knee's angle or rate, or the coil's current (current_a), not finite.
std::string nonFiniteState(const KneeModel& model, const SimTK::State& s, double current_a);

// A body that has dropped twice the fall threshold below its path has fallen.
std::string fallOf(const WalkRow& w, double fall_drop_m);

class StrokeWatch {
 public:
  explicit StrokeWatch(const Scenario& s) : scenario_(s) {}
  // Adds an event to `events` where the damper's length first passes a limit.
  std::string onSample(double t, double pct, double length_m, std::vector<StrokeEvent>& events);

 private:
  const Scenario& scenario_;
  bool beyond_ = false;
};

}  // namespace mrknee::biomech
