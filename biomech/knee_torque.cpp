#include "biomech/knee_torque.h"

#include <algorithm>
#include <cmath>

#include "actuators/state_value.h"

namespace mrknee::biomech {

using namespace SimTK;

double disturbanceTorque(const DisturbanceParams& d, double t) {
  if (d.type == DisturbanceType::None || t < d.start_s) return 0.0;
  if (d.type == DisturbanceType::Step) return d.amplitude_nm;
  if (d.type == DisturbanceType::Pulse) return t < d.start_s + d.duration_s ? d.amplitude_nm : 0.0;
  return d.amplitude_nm * std::sin(2.0 * M_PI * d.frequency_hz * (t - d.start_s));  // sine
}

double passiveTorque(double wanted, double rate, double max_damping) {
  if (rate == 0.0) return 0.0;
  return -std::clamp(-wanted / rate, 0.0, max_damping) * rate;
}

void KneeTorqueElement::realizeTopology(State& s) const {
  // The held torque enters the forces, so changing it invalidates Dynamics.
  torque_dv_ = actuators::allocateValue<Real>(forces_, s, Stage::Dynamics, 0.0);
}

void KneeTorqueElement::holdTorque(State& s, double torque_nm) const {
  Value<Real>::updDowncast(forces_.updDiscreteVariable(s, torque_dv_)) = torque_nm;
}

double KneeTorqueElement::heldTorque(const State& s) const {
  return Value<Real>::downcast(forces_.getDiscreteVariable(s, torque_dv_));
}

double KneeTorqueElement::appliedTorque(const State& s) const {
  const double held = heldTorque(s);
  return max_damping_ > 0 ? passiveTorque(held, shank_.getOneU(s, MobilizerUIndex(0)), max_damping_) : held;
}

double KneeTorqueElement::power(const State& s) const {
  return (appliedTorque(s) + disturbanceTorque(disturbance_, s.getTime())) * shank_.getOneU(s, MobilizerUIndex(0));
}

void KneeTorqueElement::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobility_forces) const {
  // The knee pin's coordinate is theta2 - theta1: with the thigh prescribed, a
  // generalized force on it is a torque on the shank about C (MODEL.md's Q2).
  const double tau = appliedTorque(s) + disturbanceTorque(disturbance_, s.getTime());
  if (tau != 0.0) shank_.applyOneMobilityForce(s, MobilizerUIndex(0), tau, mobility_forces);
}

}  // namespace mrknee::biomech
