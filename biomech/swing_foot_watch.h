// Swing replays (mode swing): the foot against the terrain, stride by stride,
// over the evaluated strides: the lowest toe and heel clearance, trips, and the
// heel strike with the knee's rate and the impact force (run.h, WalkMetrics).
#pragma once

#include <optional>
#include <string>

#include "biomech/knee_model.h"
#include "biomech/run.h"

namespace mrknee::biomech {

class SwingFootWatch {
 public:
  explicit SwingFootWatch(const Scenario& s) : scenario_(s) {}
  // Each controller sample at time t, pct of the gait cycle.
  void onSample(const KneeModel& model, const SimTK::State& s, double t, double pct);
  // Empty until the foot has once cleared the ground.
  const std::optional<WalkMetrics>& metrics() const { return walk_; }

 private:
  struct FootFrameReading {
    double heel_gap, toe_gap, heel_force, toe_force, heel_x, toe_x, heel_y;
  };
  static FootFrameReading readFoot(const KneeModel& model, const SimTK::State& s);

  const Scenario& scenario_;
  std::optional<WalkMetrics> walk_;
  int stride_ = -1, trip_stride_ = -1;
  std::string trip_where_;
  bool cleared_ = false, struck_ = false;
};

}  // namespace mrknee::biomech
