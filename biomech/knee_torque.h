// Torques applied directly on the knee pin: the external disturbance of the
// scenario, and the held torque of an ideal actuator. ideal-torque gives the
// controller exactly what it asks for, to test the laws apart from the damper;
// ideal-damper gives it only as a damper could (passiveTorque), to tell what a
// passive knee cannot do from what the seed's damper cannot.
#pragma once

#include <Simbody.h>

#include "biomech/scenario.h"

namespace mrknee::biomech {

double disturbanceTorque(const DisturbanceParams& d, double t);

// The torque of an ideal variable damper asked for `wanted` at knee rate `rate`
// (the pin's, rad/s; torque positive toward extension, as the rate): -c rate with
// c = clamp(-wanted / rate, 0, max_damping). It is the wanted torque when that
// opposes the motion and |wanted| <= max_damping |rate|, the most it can give
// when more is wanted, and 0 when the wanted torque would drive the knee. Its
// power, -c rate^2, is never positive, and it is continuous in the rate (0 at rest).
double passiveTorque(double wanted, double rate, double max_damping);

class KneeTorqueElement : public SimTK::Force::Custom::Implementation {
 public:
  // max_damping > 0: the held torque is applied as an ideal damper (passiveTorque);
  // 0: as it is (the key controller.ideal_damper.max_damping_nms_per_rad is positive).
  KneeTorqueElement(const SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& shank,
                    const DisturbanceParams& disturbance, double max_damping = 0)
      : forces_(forces), shank_(shank), disturbance_(disturbance), max_damping_(max_damping) {}
  // Torque on the shank, positive toward extension (theta2 increasing).
  void holdTorque(SimTK::State& s, double torque_nm) const;
  double heldTorque(const SimTK::State& s) const;
  // What the actuator applies: the held torque, or its passive part (Velocity stage).
  double appliedTorque(const SimTK::State& s) const;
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
  double max_damping_;
  mutable SimTK::DiscreteVariableIndex torque_dv_;
};

}  // namespace mrknee::biomech
