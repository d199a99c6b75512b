#include "biomech/hip_drive.h"

#include <cmath>

namespace mrknee::biomech {

using namespace SimTK;

double HipDriveElement::torque(const State& s) const {
  const gaits::FourierSeries::Eval r = target_(s);
  const double q = thigh_.getOneQ(s, MobilizerQIndex(0)), u = thigh_.getOneU(s, MobilizerUIndex(0));
  double pd = p_.stiffness_nm_per_rad * (r.value - q) + p_.damping_nms_per_rad * (r.d1 - u);
  if (feed_forward_) pd += feed_forward_(s);
  // tanh: the drive's gain near zero and a smooth limit at the hip's strength.
  return p_.strength_nm * std::tanh(pd / p_.strength_nm);
}

double HipDriveElement::power(const State& s) const {
  return torque(s) * thigh_.getOneU(s, MobilizerUIndex(0));
}

void HipDriveElement::calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobility_forces) const {
  thigh_.applyOneMobilityForce(s, MobilizerUIndex(0), torque(s), mobility_forces);
}

}  // namespace mrknee::biomech
