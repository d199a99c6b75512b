#include "biomech/gait_rig.h"

#include <algorithm>
#include <cmath>

#include "biomech/grf_data.h"

namespace mrknee::biomech {

using namespace SimTK;

namespace {
Vec3 originOf(const MobilizedBody& b, const State& s) { return b.getBodyOriginLocation(s); }
Vec3 velocityOf(const MobilizedBody& b, const State& s) { return b.getBodyOriginVelocity(s); }
// C1 ramp from 0 (u <= 0) to 1 (u >= 1): the sound leg's spring fades in and out
// so that its force has no jump for the integrator.
double ramp(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}
constexpr double kFadeFraction = 0.03;  // of the stride, at each end of the sound stance
}  // namespace

// Socket ---------------------------------------------------------------------

Vec3 SocketElement::forceOnThigh(const State& s) const {
  const Vec3 d = originOf(body_, s) - originOf(carrier_, s);
  const Vec3 d_dot = velocityOf(body_, s) - velocityOf(carrier_, s);
  return k_ * d + c_ * d_dot;
}

double SocketElement::power(const State& s) const {
  return -dot(forceOnThigh(s), velocityOf(body_, s) - velocityOf(carrier_, s));
}

void SocketElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  const Vec3 f = forceOnThigh(s);
  carrier_.applyBodyForce(s, SpatialVec(Vec3(0), f), body_forces);
  body_.applyBodyForce(s, SpatialVec(Vec3(0), -f), body_forces);
}

Real SocketElement::calcPotentialEnergy(const State& s) const {
  return 0.5 * k_ * (originOf(body_, s) - originOf(carrier_, s)).normSqr();
}

// Sound leg ------------------------------------------------------------------

void SoundLegElement::realizeTopology(State& s) const {
  // The centre of pressure changes the force: it invalidates Stage::Dynamics.
  anchor_dv_ = forces_.allocateDiscreteVariable(s, Stage::Dynamics, new Value<Vec2>(Vec2(0)));
}

double SoundLegElement::phase(double t) const {
  const double u = t / rig_.cycle_s - rig_.p.sound_leg_offset_pct / 100.0;
  return u - std::floor(u);
}

bool SoundLegElement::inStance(double t) const { return phase(t) < rig_.stance_fraction; }

double SoundLegElement::nextHeelStrike(double t, bool include_t) const {
  const double off = rig_.p.sound_leg_offset_pct / 100.0, T = rig_.cycle_s;
  double k = std::ceil(t / T - off);
  double t_next = (k + off) * T;
  if (t_next < t || (!include_t && t_next <= t)) t_next += T;
  return t_next;
}

Vec2 SoundLegElement::footAnchor(const State& s) const {
  return Value<Vec2>::downcast(forces_.getDiscreteVariable(s, anchor_dv_));
}

void SoundLegElement::placeFoot(State& s) const {
  // Where the foot goes if the body walks on at the nominal speed: under the hip
  // at mid-stance. Taken from the body's state, so a body that lags steps short.
  const double x = originOf(body_, s)[0] + rig_.speed_mps * rig_.cycle_s * (rig_.stance_fraction / 2 - phase(s.getTime()));
  Value<Vec2>::updDowncast(forces_.updDiscreteVariable(s, anchor_dv_)) = Vec2(x, terrain_.height(x));
}

Vec3 SoundLegElement::force(const State& s) const {
  const double t = s.getTime(), ph = phase(t), sf = rig_.stance_fraction;
  if (ph >= sf) return Vec3(0);
  const GrfSample g = measuredGrf(rig_.speed_mps, ph);
  const Vec3 feed_forward = rig_.body_weight_n * Vec3(g.ap_bw, g.vertical_bw, 0);
  // The leg's nominal length: from the foot to the nominal hip.
  const Vec2 a = footAnchor(s);
  const PathPoint nom = path_.at(t);
  const double v = rig_.speed_mps, dx0 = v * rig_.cycle_s * (ph - sf / 2), dy0 = nom.y - a[1];
  const double l0 = std::sqrt(dx0 * dx0 + dy0 * dy0), l0_d = (dx0 * v + dy0 * nom.y_d) / l0;
  const Vec3 p = originOf(body_, s), pv = velocityOf(body_, s);
  const Vec3 r(p[0] - a[0], p[1] - a[1], 0);
  const double l = r.norm(), l_d = dot(r, pv) / l;
  const double fade = ramp(ph / kFadeFraction) * ramp((sf - ph) / kFadeFraction);
  const double radial = fade * (rig_.p.sound_leg_stiffness_n_per_m * (l0 - l) -
                                rig_.p.sound_leg_damping_ns_per_m * (l_d - l0_d));
  return feed_forward + radial * r / l;
}

double SoundLegElement::power(const State& s) const { return dot(force(s), velocityOf(body_, s)); }

void SoundLegElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  body_.applyBodyForce(s, SpatialVec(Vec3(0), force(s)), body_forces);
}

// Regulator ------------------------------------------------------------------

Vec3 HipRegulatorElement::force(const State& s) const {
  const PathPoint nom = path_.at(s.getTime());
  const Vec3 p = originOf(body_, s), v = velocityOf(body_, s);
  const double w = 1.0 / rig_.p.regulator_time_s, m = rig_.p.body_mass_kg;
  return m * Vec3(w * w * (nom.x - p[0]) + 2 * w * (nom.x_d - v[0]), w * w * (nom.y - p[1]) + 2 * w * (nom.y_d - v[1]), 0);
}

double HipRegulatorElement::power(const State& s) const { return dot(force(s), velocityOf(body_, s)); }

void HipRegulatorElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  body_.applyBodyForce(s, SpatialVec(Vec3(0), force(s)), body_forces);
}

// Work ledger ----------------------------------------------------------------

void WorkLedger::realizeTopology(State& s) const {
  z0_ = forces_.allocateZ(s, Vector(static_cast<int>(WorkChannel::Count), 0.0));
}

double WorkLedger::work(const State& s, WorkChannel c) const {
  return forces_.getZ(s)[z0_ + static_cast<int>(c)];
}

double WorkLedger::power(const State& s, WorkChannel c) const {
  switch (c) {
    case WorkChannel::ThighDrive: {
      if (src_.hip_drive_power) return src_.hip_drive_power(s);
      // The generalized force that keeps the thigh on its prescribed angle.
      thread_local Vector motion_forces;  // scratch, overwritten: spares an allocation a realization
      src_.matter->findMotionForces(s, motion_forces);
      // Simbody returns them with the sign of a residual (what the motion removes from
      // the applied forces); the power the drive puts in is the opposite, which the
      // stride energy balance (tests) confirms.
      return -src_.thigh.getOneFromUPartition(s, 0, motion_forces) * src_.thigh.getOneU(s, MobilizerUIndex(0));
    }
    case WorkChannel::SoundLeg:
      return src_.sound_leg->power(s);
    case WorkChannel::Regulator:
      return src_.regulator->power(s);
    case WorkChannel::Damper:
      return src_.damper_power(s);
    case WorkChannel::Socket:
      return src_.socket->power(s);
    case WorkChannel::KneeStop: {
      if (!src_.knee_stop) return 0.0;
      // Scratch zeroed here (the element adds into it): spares three allocations a realization.
      thread_local Vector_<SpatialVec> bf;
      thread_local Vector_<Vec3> pf;
      thread_local Vector mf;
      bf.resize(src_.matter->getNumBodies());
      pf.resize(src_.matter->getNumParticles());
      mf.resize(s.getNU());
      bf = SpatialVec(Vec3(0), Vec3(0));
      pf = Vec3(0);
      mf = 0.0;
      src_.knee_stop->calcForceContribution(s, bf, pf, mf);
      return src_.shank.getOneFromUPartition(s, 0, mf) * src_.shank.getOneU(s, MobilizerUIndex(0));
    }
    case WorkChannel::Contact:
      return src_.foot->power(s);
    case WorkChannel::Count:
      break;
  }
  return 0.0;
}

void WorkLedger::realizeAcceleration(const State& s) const {
  Vector& zdot = forces_.updZDot(s);
  for (int c = 0; c < static_cast<int>(WorkChannel::Count); ++c) zdot[z0_ + c] = power(s, static_cast<WorkChannel>(c));
}

}  // namespace mrknee::biomech
