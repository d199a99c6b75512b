// The thigh angle a transfemoral amputee walks with (mode walk): the healthy
// reference's thigh in swing, its leg line (hip to ankle) in stance.
//
// Why: the seed's knee is held on its extension stop through stance (its damper
// gives at most 6 N m there, GAIT_RIG.md), so the stance leg is one straight
// segment and its orientation is the thigh's. A thigh prescribed with the
// healthy angle would carry the hip over the foot at the speed of a leg that
// flexes 20 deg in loading response: with a straight leg the hip then advances
// half as fast as the body's momentum (86 against 160 mm over the first 12 % at
// Camargo's normal speed), and the socket drags the foot (40 to 57 mm of slip)
// and lands it 14 % late at 2.5 body weights (measured, December 2026). Taking
// the healthy leg line instead keeps the hip's progression over the foot that
// the reference person had. The thigh also retracts before heel strike to that
// line (7 deg at Camargo's normal speed), as amputees do: they extend the hip in
// terminal swing to straighten a passive knee and load it (Seroussi et al. 1996,
// Arch Phys Med Rehabil 77:1209, increased hip extensor work in late swing and
// early stance of above-knee amputees).
#pragma once

#include "biomech/scenario.h"
#include "gaits/gait_reference.h"

namespace mrknee::biomech {

class ProstheticThigh {
 public:
  ProstheticThigh(const Scenario& sc, const gaits::GaitReference& reference);
  // The prescribed thigh angle (rad, rad/s, rad/s^2) at time t.
  gaits::FourierSeries::Eval at(double t) const;
  // The healthy reference's leg line, hip to ankle, from the downward vertical (forward +).
  gaits::FourierSeries::Eval legLine(double t) const;
  // The reference's knee flexion at heel strike (rad): where its swing lands.
  double landingKnee() const { return ref_.at(0.0).knee; }
  // How much of the leg line the thigh takes, 0 (healthy thigh) to 1, at gait phase p in [0, 1).
  gaits::FourierSeries::Eval weight(double p) const;

 private:
  const gaits::GaitReference& ref_;
  double lt_, ls_;
  bool enabled_;
  double release0_, release1_, catch0_;  // phases
};

}  // namespace mrknee::biomech
