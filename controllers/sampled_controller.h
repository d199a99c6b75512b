// The Simbody adapter that runs a ControlLaw as a sampled controller: a
// PeriodicEventHandler at the controller rate reads the sensor, calls the law and
// holds the command (zero-order hold) in the damper element until the next sample.
// The controller's memory (sensor filter, law integrals) lives in the State.
#pragma once

#include <Simbody.h>

#include <functional>
#include <memory>

#include "controllers/laws.h"
#include "controllers/load_sensor.h"
#include "controllers/sensor.h"
#include "gaits/gaits.h"

namespace mrknee::controllers {

struct ControllerMemory {
  SensorMemory sensor;
  LoadSensorMemory load;
  LawMemory law;
  double last_t = 0.0;
  double last_wanted_current_a = 0.0;  // for the lag's lead compensation
};

// Lead compensation of the coil's first-order lag: the command that makes a
// lag of time constant tau follow the wanted current, I + tau dI/dt, from the
// backward difference over one sample, clamped to [0, i_max].
double leadCompensate(double wanted_a, double last_wanted_a, double tau_s, double dt_s, double i_max_a);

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

// Where the command goes: the MR damper's held current, or (for tests of the
// laws alone) an ideal actuator that applies the wanted torque exactly.
class ActuatorPort {
 public:
  virtual ~ActuatorPort() = default;
  virtual void hold(SimTK::State& s, const ControlOutput& out) const = 0;
};

// The thigh's true angle, rate and acceleration in a state (the hip drive's).
using ThighTruth = std::function<gaits::FourierSeries::Eval(SimTK::State& s)>;

// What walking adds to the sensors' truth: the hip's acceleration (the thigh
// IMU's accelerometer) and the pylon's load (axial force, compression +, and the
// ground reaction's moment about the knee axis, flexing +).
struct WalkTruth {
  double hip_ax, hip_ay, pylon_axial_n, pylon_moment_nm;
};
using WalkSensing = std::function<WalkTruth(SimTK::State& s)>;

// The gait clock the reference is read at, and its rate: (t, 1) unless a person
// keeps a clock of its own (biomech/person.h), whose phase the knee is then
// assumed to know (an ideal phase estimator).
struct ReferenceClock {
  double time_s, rate;
};
using ClockReading = std::function<ReferenceClock(const SimTK::State& s)>;

// What a sampled controller is wired to. Set each field by name after default
// construction (parts.law = ...), so that no reordering of the fields can swap
// two of them; the constructor refuses parts whose required fields are unset.
struct SampledControllerParts {
  // Required.
  double period_s = 0.0;
  const ControlLaw* law = nullptr;             // owned by the caller, outlives the system
  SensorParams sensor;
  const gaits::GaitReference* reference = nullptr;  // the shank reference and the gait clock
  ThighTruth thigh_truth;                      // what the thigh sensor reads
  const ActuatorPort* actuator = nullptr;
  const ControllerMemoryElement* memory = nullptr;
  SimTK::MobilizedBody shank;                  // for the true knee angle the sensor reads
  // Optional.
  SampleObserver* observer = nullptr;
  double lag_compensation_tau_s = 0.0;  // 0: off
  double i_max_a = 0.0;
  const actuators::MrDamperElement* damper = nullptr;  // for the law's internal states (Bouc-Wen); may be null
  WalkSensing walk;            // null on the bench and in swing replays
  double body_weight_n = 0.0;  // walking: what the knee is configured for
  LoadSensorParams load_sensor;
  ClockReading clock;  // null: the simulation's time
};

class SampledController : public SimTK::PeriodicEventHandler {
 public:
  // Throws std::invalid_argument naming the first required part left unset.
  explicit SampledController(const SampledControllerParts& parts);
  void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& should_terminate) const override;
  // One sample: sense, compute, hold. Returns false when the observer asked to stop.
  bool sample(SimTK::State& s) const;

 private:
  SampledControllerParts parts_;
};

}  // namespace mrknee::controllers
