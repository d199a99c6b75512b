// Torques applied directly on the knee pin: the external disturbance of the
// scenario, and the held torque of the ideal actuator (a test plant that gives
// the controller exactly what it asks for, to test the laws apart from the damper).
#pragma once

#include <Simbody.h>

#include "biomech/scenario.h"

namespace mrknee::biomech {

double disturbanceTorque(const DisturbanceParams& d, double t);

class KneeTorqueElement : public SimTK::Force::Custom::Implementation {
 public:
  KneeTorqueElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& shank,
                    const DisturbanceParams& disturbance)
      : forces_(forces), shank_(shank), disturbance_(disturbance) {}
  // Torque on the shank, positive toward extension (theta2 increasing).
  void holdTorque(SimTK::State& s, double torque_nm) const;
  double heldTorque(const SimTK::State& s) const;
  // Into the multibody system (the walking rig's work ledger): the torque times the knee pin's rate.
  double power(const SimTK::State& s) const;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& s) const override;

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  SimTK::MobilizedBody shank_;
  DisturbanceParams disturbance_;
  mutable SimTK::DiscreteVariableIndex torque_dv_;
};

}  // namespace mrknee::biomech
