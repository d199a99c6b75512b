// The noise floor of a scenario's metrics: how far they move between references
// that differ only below anything physical. With the default 12-bit knee sensor
// the closed loop is discontinuous in the state (an angle on one side of an ADC
// step or the other changes the command), so two exact integrations started a
// microdegree apart end tenths of a degree apart and no integrator can promise a
// pointwise bound there (tests/test_fast_integrator.cpp). What can be promised
// is that an integrator's metrics are as close to the reference as the
// reference's own ensemble is: this is that ensemble and the distance.
#pragma once

#include <string>
#include <vector>

#include "biomech/run.h"

namespace mrknee::biomech {

struct MetricNoiseFloor {
  std::vector<const char*> names;    // metrics.json's names
  std::vector<double> mean, sd;      // over the ensemble; sd at least the metric's resolution
  int members = 0;
};

// The ensemble: RK-Merson at accuracies 1e-6 to 1e-10, and at 1e-8 started
// 1e-6, 1e-5, 1e-4, 3e-4 and 1e-3 deg off the reference knee either side (15
// runs). A metric on which they all agree gets a floor of its resolution (a
// thousandth of its unit; one sample of a percent or fraction).
MetricNoiseFloor metricNoiseFloor(const Scenario& s);
// A cheaper ensemble around the scenario's own integrator: started on the
// reference knee and 1e-6, 1e-5, 1e-4 and 1e-3 deg off either side (9 runs).
// What two builds of the same model (two Simbody libraries) must agree within.
MetricNoiseFloor metricNoiseFloorOfStarts(const Scenario& s);
// Mean and standard deviation of each metric over an ensemble.
MetricNoiseFloor noiseFloorOf(const std::vector<Metrics>& ensemble);

// The largest |metric - mean| / sd over the metrics, and its name.
struct MetricZ {
  double z = 0;
  std::string name;
};
MetricZ worstMetricZ(const MetricNoiseFloor& floor, const Metrics& m);

}  // namespace mrknee::biomech
