// The MR damper as a Simbody force element between station B (on the thigh-side
// knee link) and station D (on the shank-side shell). Length and lengthening
// rate come from the stations; the moment arm is whatever the geometry makes it.
// The coil current is a continuous state with first-order lag toward the held
// command (a discrete variable written by the sampled controller).
#pragma once

#include <Simbody.h>

#include "actuators/sigmoid.h"

namespace mrknee::actuators {

struct DamperParams {
  bool enabled = true;
  SigmoidParams law = seedSigmoidParams();
  double tau_s = 0.010;           // coil lag; the seed's ~10 ms response time (section 1)
  double i_max_a = 2.0;           // the seed's highest tested current (Table 4)
  double initial_current_a = 0.0;
  // Stroke: the seed needs at least 33.3 mm (193.7 to 227 mm, section 2.1); these
  // limits leave a margin on both sides of the default run's range.
  double length_min_m = 0.190;
  double length_max_m = 0.235;
  double ref_length_m = 0.2125;   // x = 0 of the sigmoid law: mid-stroke
  double coil_resistance_ohm = 1.25;  // 5 W at 2 A: the seed's ~5 W typical consumption (section 1)
};

// What the element is doing in a given state, in SI.
struct DamperReading {
  double length_m, velocity_m_s, force_n, current_a, command_a;
};

class MrDamperElement : public SimTK::Force::Custom::Implementation {
 public:
  MrDamperElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body_b,
                  const SimTK::Vec3& station_b, const SimTK::MobilizedBody& body_d,
                  const SimTK::Vec3& station_d, const DamperParams& params);

  const DamperParams& params() const { return params_; }
  DamperReading read(const SimTK::State& s) const;
  double current(const SimTK::State& s) const;
  double command(const SimTK::State& s) const;
  // Holds a new command (clamped to [0, Imax]) until the next call.
  void setCommand(SimTK::State& s, double current_a) const;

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
  double forceOf(double length_m, double rate_m_s, double current_a) const;

  const SimTK::GeneralForceSubsystem& forces_;
  SimTK::MobilizedBody body_b_, body_d_;
  SimTK::Vec3 station_b_, station_d_;
  DamperParams params_;
  // Indices of the element's own state, set once in realizeTopology (Simbody's
  // pattern for topology-stage cache; not run data).
  mutable SimTK::ZIndex current_z_;
  mutable SimTK::DiscreteVariableIndex command_dv_;
};

}  // namespace mrknee::actuators
