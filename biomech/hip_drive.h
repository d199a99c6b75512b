// The person's hip as a drive of limited strength (mode walk, walk.hip_drive:
// torque): a stiff PD toward the prosthetic thigh's angle (prosthetic_thigh.h),
// saturated smoothly at the hip's strength, in place of a Motion that prescribes
// the angle against the clock.
//
// Why: a prescribed thigh does whatever work the ground's resistance asks. At
// 1.10 m/s its release flexed a thigh whose foot was still loaded and the
// reaction reached 7 body weights (README, "What walking shows"). A real hip
// yields there: peak hip moments of walking are about 1 N m/kg (Winter,
// Biomechanics and Motor Control of Human Movement, 4th ed., 2009, ch. 5).
#pragma once

#include <Simbody.h>

#include <functional>

#include "gaits/fourier.h"

namespace mrknee::biomech {

struct HipDriveParams {
  double stiffness_nm_per_rad, damping_nms_per_rad, strength_nm;
};

// The target angle (rad, rad/s, rad/s^2) and a feed-forward torque (N m), from the state.
using HipTarget = std::function<gaits::FourierSeries::Eval(const SimTK::State&)>;
using HipFeedForward = std::function<double(const SimTK::State&)>;

class HipDriveElement : public SimTK::Force::Custom::Implementation {
 public:
  HipDriveElement(const SimTK::MobilizedBody& thigh, HipTarget target, HipFeedForward feed_forward, HipDriveParams p)
      : thigh_(thigh), target_(std::move(target)), feed_forward_(std::move(feed_forward)), p_(p) {}
  double torque(const SimTK::State& s) const;  // on the thigh about its pin, flexing +
  double power(const SimTK::State& s) const;   // into the multibody system
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  SimTK::MobilizedBody thigh_;
  HipTarget target_;
  HipFeedForward feed_forward_;  // may be null
  HipDriveParams p_;
};

}  // namespace mrknee::biomech
