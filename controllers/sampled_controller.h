// The Simbody adapter that runs a ControlLaw as a sampled controller: a
// PeriodicEventHandler at the controller rate reads the sensor, calls the law and
// holds the command (zero-order hold) in the damper element until the next sample.
// The controller's memory (sensor filter, law integrals) lives in the State.
#pragma once

#include <Simbody.h>

#include <memory>

#include "actuators/damper_element.h"
#include "controllers/laws.h"
#include "controllers/sensor.h"
#include "gaits/gaits.h"

namespace mrknee::controllers {

struct ControllerMemory {
  SensorMemory sensor;
  LawMemory law;
  double last_t = 0.0;
};

// Owns the controller's memory as a discrete variable of the State. It applies
// no force; Force::Custom is Simbody's way for an element to own state.
class ControllerMemoryElement : public SimTK::Force::Custom::Implementation {
 public:
  explicit ControllerMemoryElement(const SimTK::GeneralForceSubsystem& forces) : forces_(forces) {}
  const ControllerMemory& get(const SimTK::State& s) const;
  ControllerMemory& upd(SimTK::State& s) const;
  void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  mutable SimTK::DiscreteVariableIndex memory_dv_;
};

// Called at every sample with the state before the new command takes effect.
// Returning false ends the run (Simbody's shouldTerminate).
class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  virtual bool onSample(const SimTK::State& s, const Measurement& m, const ControlOutput& out) = 0;
};

struct SampledControllerParts {
  double period_s;
  const ControlLaw* law;                       // owned by the caller, outlives the system
  SensorParams sensor;
  const gaits::GaitReference* reference;       // thigh (the rig) and shank reference
  const actuators::MrDamperElement* damper;
  const ControllerMemoryElement* memory;
  SimTK::MobilizedBody thigh, shank;           // for the true knee angle the sensor reads
  SampleObserver* observer = nullptr;
};

class SampledController : public SimTK::PeriodicEventHandler {
 public:
  explicit SampledController(const SampledControllerParts& parts);
  void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& should_terminate) const override;
  // One sample: sense, compute, hold. Returns false when the observer asked to stop.
  bool sample(SimTK::State& s) const;

 private:
  SampledControllerParts parts_;
};

}  // namespace mrknee::controllers
