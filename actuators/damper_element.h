// The MR damper as a Simbody force element between station B (on the thigh-side
// knee link) and station D (on the shank-side shell). Length and lengthening
// rate come from the stations; the moment arm is whatever the geometry makes it.
// The coil current is a continuous state with first-order lag toward the held
// command (a discrete variable written by the sampled controller). Bouc-Wen's
// internal displacement y and evolutionary variable z are further continuous
// states (mm), allocated only for that law.
//
// CoilModel::ClosedForm replaces the current's state by the lag's exact solution
// over each hold: a first-order lag tau i' = c - i toward a command c held from
// t_k gives i(t) = c + (i_k - c) exp(-(t - t_k) / tau). The current is then a
// function of time and of the hold, with no integration error and no stiff state
// (an explicit step needs h < 2 tau on the state); the fixed-step path uses it.
// The Z entry stays allocated (its rate is 0) so the law's states keep their place.
#pragma once

#include <Simbody.h>

#include "actuators/damper_law.h"

namespace mrknee::actuators {

// What the element is doing in a given state, in SI.
struct DamperReading {
  double length_m, velocity_m_s, force_n, current_a, command_a;
};

enum class CoilModel { State, ClosedForm };

// The hold of the closed form: the command c and the current i_k at its start t_k.
struct CoilHold {
  double command_a, start_current_a, start_s;
};

class MrDamperElement : public SimTK::Force::Custom::Implementation {
 public:
  MrDamperElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body_b,
                  const SimTK::Vec3& station_b, const SimTK::MobilizedBody& body_d,
                  const SimTK::Vec3& station_d, const DamperParams& params, CoilModel coil = CoilModel::State);
  CoilModel coilModel() const { return coil_; }

  const DamperParams& params() const { return params_; }
  DamperReading read(const SimTK::State& s) const;
  double current(const SimTK::State& s) const;
  double command(const SimTK::State& s) const;
  // Holds a new command (clamped to [0, Imax]) until the next call.
  void setCommand(SimTK::State& s, double current_a) const;
  // Bouc-Wen's states ({0, 0} for the other laws).
  BoucWenState internalState(const SimTK::State& s) const;
  // Starts them as a fresh test does: y at the piston (y = x), z = 0. Needs the
  // state realized to Position.
  void startInternalState(SimTK::State& s) const;

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

 private:
  struct Kinematics {
    SimTK::Vec3 unit_bd;  // from B to D
    double length, rate;
  };
  Kinematics kinematics(const SimTK::State& s) const;
  double forceOf(const SimTK::State& s, double length_m, double rate_m_s, double current_a) const;

  const SimTK::GeneralForceSubsystem& forces_;
  SimTK::MobilizedBody body_b_, body_d_;
  SimTK::Vec3 station_b_, station_d_;
  DamperParams params_;
  CoilModel coil_;
  // Indices of the element's own state, set once in realizeTopology (Simbody's
  // pattern for topology-stage cache; not run data).
  mutable SimTK::ZIndex current_z_;
  mutable SimTK::DiscreteVariableIndex command_dv_;  // Real (State) or CoilHold (ClosedForm)
};

}  // namespace mrknee::actuators
