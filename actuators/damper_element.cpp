#include "actuators/damper_element.h"

#include <algorithm>
#include <cmath>

#include "actuators/state_value.h"

namespace mrknee::actuators {

using namespace SimTK;

MrDamperElement::MrDamperElement(const GeneralForceSubsystem& forces, const MobilizedBody& body_b,
                                 const Vec3& station_b, const MobilizedBody& body_d, const Vec3& station_d,
                                 const DamperParams& params, CoilModel coil)
    : forces_(forces), body_b_(body_b), body_d_(body_d), station_b_(station_b), station_d_(station_d),
      params_(params), coil_(coil) {}

void MrDamperElement::realizeTopology(State& s) const {
  const double i0 = std::clamp(params_.initial_current_a, 0.0, params_.i_max_a);
  // The coil current first, then the law's own states (none for the default
  // sigmoid, whose Z is then exactly the one-element vector it always was).
  Vector z0(1 + internalStateCount(params_.model), 0.0);
  z0[0] = i0;
  current_z_ = forces_.allocateZ(s, z0);
  // As a state, the command only changes the current's derivative, so holding a
  // new one invalidates the acceleration stage and nothing earlier. In closed
  // form the hold sets the current, hence the force: the dynamics stage (the
  // lowest it affects; Position and Velocity stay valid across a sample).
  if (coil_ == CoilModel::ClosedForm)
    command_dv_ = allocateValue(forces_, s, Stage::Dynamics, CoilHold{i0, i0, 0.0});
  else
    command_dv_ = allocateValue<Real>(forces_, s, Stage::Acceleration, i0);
}

void MrDamperElement::realizeAcceleration(const State& s) const {
  const Real i = current(s);
  forces_.updZDot(s)[current_z_] = coil_ == CoilModel::ClosedForm ? 0.0 : (command(s) - i) / params_.tau_s;
  if (params_.model == DamperModel::BoucWen) {
    const Kinematics k = kinematics(s);
    const BoucWenRates r = boucWenRates(params_.bouc_wen, i, 1e3 * (k.length - params_.ref_length_m), 1e3 * k.rate,
                                        internalState(s));
    forces_.updZDot(s)[current_z_ + 1] = r.y_mm_s;
    forces_.updZDot(s)[current_z_ + 2] = r.z_mm_s;
  }
}

BoucWenState MrDamperElement::internalState(const State& s) const {
  if (params_.model != DamperModel::BoucWen) return {};
  const Vector& z = forces_.getZ(s);
  return {z[current_z_ + 1], z[current_z_ + 2]};
}

void MrDamperElement::startInternalState(State& s) const {
  if (params_.model != DamperModel::BoucWen) return;
  const double x_mm = 1e3 * (kinematics(s).length - params_.ref_length_m);
  forces_.updZ(s)[current_z_ + 1] = x_mm;
  forces_.updZ(s)[current_z_ + 2] = 0.0;
}

double MrDamperElement::current(const State& s) const {
  if (coil_ == CoilModel::State) return forces_.getZ(s)[current_z_];
  const CoilHold& h = Value<CoilHold>::downcast(forces_.getDiscreteVariable(s, command_dv_)).get();
  if (params_.tau_s <= 0) return h.command_a;  // no lag
  return h.command_a + (h.start_current_a - h.command_a) * std::exp(-(s.getTime() - h.start_s) / params_.tau_s);
}

double MrDamperElement::command(const State& s) const {
  if (coil_ == CoilModel::ClosedForm)
    return Value<CoilHold>::downcast(forces_.getDiscreteVariable(s, command_dv_)).get().command_a;
  return Value<Real>::downcast(forces_.getDiscreteVariable(s, command_dv_));
}

void MrDamperElement::setCommand(State& s, double current_a) const {
  const double c = std::clamp(current_a, 0.0, params_.i_max_a);
  if (coil_ == CoilModel::State) {
    Value<Real>::updDowncast(forces_.updDiscreteVariable(s, command_dv_)) = c;
    return;
  }
  // The new hold starts from the current the old one reached now.
  const CoilHold h{c, current(s), s.getTime()};
  Value<CoilHold>::updDowncast(forces_.updDiscreteVariable(s, command_dv_)).upd() = h;
}

MrDamperElement::Kinematics MrDamperElement::kinematics(const State& s) const {
  const Vec3 pb = body_b_.findStationLocationInGround(s, station_b_);
  const Vec3 pd = body_d_.findStationLocationInGround(s, station_d_);
  const Vec3 vb = body_b_.findStationVelocityInGround(s, station_b_);
  const Vec3 vd = body_d_.findStationVelocityInGround(s, station_d_);
  const Vec3 bd = pd - pb;
  Kinematics k;
  k.length = bd.norm();
  k.unit_bd = bd / k.length;
  k.rate = dot(k.unit_bd, vd - vb);
  return k;
}

double MrDamperElement::forceOf(const State& s, double length_m, double rate_m_s, double current_a) const {
  // The laws' units are mm and mm/s (seed Table 4); SI outside.
  return damperForce(params_, current_a, 1e3 * (length_m - params_.ref_length_m), 1e3 * rate_m_s,
                     internalState(s));
}

void MrDamperElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&,
                                Vector&) const {
  if (!params_.enabled) return;
  const Kinematics k = kinematics(s);
  const double f = forceOf(s, k.length, k.rate, current(s));
  // F > 0 resists lengthening: it pulls D toward B and B toward D.
  body_d_.applyForceToBodyPoint(s, station_d_, -f * k.unit_bd, body_forces);
  body_b_.applyForceToBodyPoint(s, station_b_, f * k.unit_bd, body_forces);
}

DamperReading MrDamperElement::read(const State& s) const {
  const Kinematics k = kinematics(s);
  const double i = current(s);
  return {k.length, k.rate, params_.enabled ? forceOf(s, k.length, k.rate, i) : 0.0, i, command(s)};
}

}  // namespace mrknee::actuators
