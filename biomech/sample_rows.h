// What the recorder writes at each controller sample (run.cpp, Recorder): the
// state in the units of timeseries.csv, with the signals derived from it (the
// knee torque through the damper's moment arm, the error to the reference at the
// gait clock), and when walking whole cycles the rig's row beside it.
#pragma once

#include "biomech/knee_model.h"
#include "biomech/run.h"

namespace mrknee::biomech {

// d: the damper's reading in s (the recorder reads it once for the row and its checks).
SampleRow sampleRow(const KneeModel& model, const geometry::Stations& stations, const SimTK::State& s,
                    const actuators::DamperReading& d, const controllers::ControlOutput& c);

// Whole-cycle walking: the body's hip and its path, the ground reaction, the
// pylon's true load, the foot's contacts, the sound leg, the works and energies.
WalkRow walkRow(const KneeModel& model, const SimTK::State& s, const controllers::Measurement& m);

}  // namespace mrknee::biomech
