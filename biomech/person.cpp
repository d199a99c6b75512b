#include "biomech/person.h"

#include <algorithm>
#include <cmath>

#include "biomech/grf_data.h"
#include "actuators/state_value.h"

namespace mrknee::biomech {

using namespace SimTK;

namespace {

// The person's discrete state: its event counters, what each leg is doing and
// since when, the sound foot, and the waits of its clock.
enum Field : int {
  kStrideP = 0,   // prosthetic heel strikes so far: tau's stride index
  kStanceP,       // 1 while the prosthetic foot is on the ground
  kStrikeTimeP,   // the last prosthetic heel strike (s)
  kStrikeAngleP,  // the prosthetic leg angle then (rad)
  kStrikesS,      // sound heel strikes so far
  kStateS,        // sound leg: 0 swing, 1 stance, 2 fading out
  kStrikeTimeS, kToeOffTimeS,
  kFootX, kFootY, kSlope,
  kStrikeAngleS,  // the sound leg angle at its heel strike
  kReleased,      // the swing release of this stride has happened
  kCaught,        // the terminal catch of this stride has started
  kWaitStart,     // when the current wait began (s), or -1
  kTimedOut,      // the last catch gave up waiting for the knee
  kStrikeTauS,    // the person's clock at the sound heel strike
  kLastStrikeXS, kLastStrikeTS,  // the hip's x and t at the previous sound heel strike
  kPushI, kPush,  // the speed regulator's integral and its push (BW)
  kFieldCount
};

double ramp(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

}  // namespace

PersonElement::PersonElement(const GeneralForceSubsystem& forces, const MobilizedBody& body, const MobilizedBody& thigh,
                             const MobilizedBody& shank, const RigSetup& rig, const HipPath& path,
                             const TerrainProfile& terrain, const FootContactElement& foot,
                             const ProstheticThigh& pattern, double friction, double leg_length_m, PersonParams p)
    : forces_(forces), body_(body), thigh_(thigh), shank_(shank), rig_(rig), path_(path), terrain_(terrain),
      foot_(foot), pattern_(pattern), friction_(friction), leg_length_m_(leg_length_m), p_(p),
      lift_vertical_(p_.sound_lift == SoundLift::Vertical) {
  const double T = rig_.cycle_s;
  psi_contra_ref_ = pattern_.legLine(rig_.p.sound_leg_offset_pct / 100.0 * T).value;
  psi_hs_ref_ = pattern_.legLine(0.0).value;
  psi_to_ref_ = pattern_.legLine(rig_.stance_fraction * T).value;
  catch_knee_rad_ = std::max(p_.catch_knee_rad, pattern_.landingKnee() + p_.catch_margin_rad);
}

void PersonElement::realizeTopology(State& s) const {
  Vector init(kFieldCount, 0.0);
  init[kWaitStart] = -1;
  dv_ = actuators::allocateValue(forces_, s, Stage::Dynamics, init);
  z_ = forces_.allocateZ(s, Vector(1, 0.0));
}

const Vector& PersonElement::dv(const State& s) const {
  return Value<Vector>::downcast(forces_.getDiscreteVariable(s, dv_)).get();
}
Vector& PersonElement::updDv(State& s) const {
  return Value<Vector>::updDowncast(forces_.updDiscreteVariable(s, dv_)).upd();
}

double PersonElement::tau(const State& s) const { return forces_.getZ(s)[z_]; }
long PersonElement::prostheticStrikes(const State& s) const { return std::lround(dv(s)[kStrideP]); }
long PersonElement::soundStrikes(const State& s) const { return std::lround(dv(s)[kStrikesS]); }
bool PersonElement::extensionTimedOut(const State& s) const { return dv(s)[kTimedOut] != 0; }
bool PersonElement::soundInStance(const State& s) const { return dv(s)[kStateS] != 0; }
Vec2 PersonElement::soundFoot(const State& s) const { return Vec2(dv(s)[kFootX], dv(s)[kFootY]); }

double PersonElement::legAngle(const State& s) const {
  const Vec3 hip = thigh_.getBodyOriginLocation(s);
  const Vec3 ankle = shank_.findStationLocationInGround(s, Vec3(0, -leg_length_m_, 0));
  return std::atan2(ankle[0] - hip[0], hip[1] - ankle[1]);
}

double PersonElement::footLoad(const State& s) const {
  double fy = 0;
  for (int i = 0; i < foot_.sphereCount(); ++i) fy += std::max(0.0, foot_.read(s, i).force[1]);
  return fy;
}

double PersonElement::soundStancePhase(const State& s) const {
  // The sound leg's angle from its heel strike toward its reference toe-off
  // angle (the mirror image of the heel strike's, for a foot placed half a
  // stance ahead), never past 1.3.
  const Vector& d = dv(s);
  const Vec3 hip = body_.getBodyOriginLocation(s);
  const double h = hip[1] - d[kFootY], psi = std::atan2(hip[0] - d[kFootX], h);
  const double psi0 = d[kStrikeAngleS];  // < 0: the foot ahead
  const double psi1 = std::atan2(0.5 * rig_.speed_mps * rig_.cycle_s * rig_.stance_fraction, h);  // toe-off, > 0
  const double span = psi1 - psi0;
  return std::clamp(span > 1e-6 ? (psi - psi0) / span : 0.0, 0.0, 1.3);
}

double PersonElement::mechanicalPhase(const State& s) const {
  const Vector& d = dv(s);
  const double toe_off = rig_.toe_off_fraction;
  if (d[kStanceP] != 0 && d[kReleased] == 0) {
    const double psi0 = d[kStrikeAngleP], span = psi0 - psi_to_ref_;
    const double sigma = std::clamp(span > 1e-6 ? (psi0 - legAngle(s)) / span : 0.0, 0.0, 1.3);
    return sigma * toe_off;
  }
  if (d[kStateS] != 0) return rig_.p.sound_leg_offset_pct / 100.0 + rig_.stance_fraction * soundStancePhase(s);
  return tau(s) / rig_.cycle_s - d[kStrideP];  // no leg to read: no correction
}

double PersonElement::tauRate(const State& s) const {
  const Vector& d = dv(s);
  if (d[kWaitStart] >= 0) return p_.wait_rate;
  const double phi = tau(s) / rig_.cycle_s - d[kStrideP];
  return std::clamp(1.0 + p_.entrainment_gain * (mechanicalPhase(s) - phi), p_.rate_min, p_.rate_max);
}

void PersonElement::realizeAcceleration(const State& s) const { forces_.updZDot(s)[z_] = tauRate(s); }

double PersonElement::soundFade(const State& s) const {
  const Vector& d = dv(s);
  if (d[kStateS] == 0) return 0.0;
  const double t = s.getTime(), in = ramp((t - d[kStrikeTimeS]) / p_.fade_s);
  return d[kStateS] == 2 ? in * (1 - ramp((t - d[kToeOffTimeS]) / p_.fade_s)) : in;
}

Vec3 PersonElement::soundForce(const State& s) const {
  const double fade = soundFade(s);
  if (fade <= 0) return Vec3(0);
  const Vector& d = dv(s);
  // The measured reaction at the person's clock since this stance began. Indexed
  // by the leg's angle instead, a braking reaction holds back a body that slows,
  // which slows the angle's phase and keeps the braking on (the body stalled
  // within 2 s). Indexed by t, the reaction ran out before a slower stride's
  // stance did (first peak 1.65 BW at 1.16 m/s; at tau 1.21).
  const double sigma = (tau(s) - d[kStrikeTauS]) / (rig_.stance_fraction * rig_.cycle_s);
  const GrfSample g = measuredGrf(rig_.speed_mps, std::clamp(sigma, 0.0, 1.0) * rig_.stance_fraction);
  // The speed regulator's push: a half-sine over the second half of the stance
  // to push and over the first to brake. A leg can push the body forward only from
  // behind it and hold it back only from ahead of it (pushOnly).
  // No slope term: in the world's axes a steady walk on any slope needs no net
  // horizontal impulse, only W T vertically. The W T sin(gamma) of the ramp
  // literature is along the slope, a force plate's fore-aft axis on the ramp
  // (docs/GAIT_RIG.md).
  const double u = d[kPush] >= 0 ? (sigma - 0.5) / 0.5 : sigma / 0.5;
  const double push = u > 0 && u < 1 ? d[kPush] * std::sin(M_PI * u) : 0.0;
  const Vec3 feed_forward = rig_.body_weight_n * Vec3(g.ap_bw + push, g.vertical_bw, 0);
  // A spring on the hip's height alone, toward the path's height over the terrain
  // under the hip (its excursion at the person's clock: lowest in its double
  // supports); vertical, or along the leg (PersonParams::sound_lift).
  const Vec3 p = body_.getBodyOriginLocation(s), v = body_.getBodyOriginVelocity(s);
  const PathPoint nom = path_.over(p[0], v[0], tau(s));
  const Vec3 r(p[0] - d[kFootX], p[1] - d[kFootY], 0);
  const double l = r.norm();
  const double k = rig_.p.sound_leg_stiffness_n_per_m, c = rig_.p.sound_leg_damping_ns_per_m;
  Vec3 lift(0);
  if (lift_vertical_) {
    lift[1] = k * (nom.y - p[1]) - c * (v[1] - nom.y_d);
  } else {
    // The rest length is the leg that would put the hip at the path's height, at
    // the body's actual distance from the foot.
    const double dy0 = nom.y - d[kFootY], l0 = std::sqrt(r[0] * r[0] + dy0 * dy0);
    const double l0_d = (r[0] * v[0] + dy0 * nom.y_d) / l0, l_d = dot(r, v) / l;
    lift = (k * (l0 - l) - c * (l_d - l0_d)) * r / l;
  }
  return pushOnly(fade * (feed_forward + lift), r / l, d[kSlope], friction_);
}

double PersonElement::soundPower(const State& s) const { return dot(soundForce(s), body_.getBodyOriginVelocity(s)); }

gaits::FourierSeries::Eval PersonElement::thighTarget(const State& s) const {
  // In stance the leg is driven at the pattern's own rate (the person's intended
  // cadence): at the entrained rate, a leg that slows would slow its target too and
  // lose the drive that keeps it going (the body stalled in its second stance).
  const Vector& d = dv(s);
  const bool stance = d[kStanceP] != 0 && d[kReleased] == 0;
  const double rate = stance ? 1.0 : tauRate(s);
  const gaits::FourierSeries::Eval e = pattern_.at(tau(s));
  if (stance) {
    // A softer hip in stance: the drive's PD at stance_hip_gain of its swing value
    // (a target drawn that far from the thigh's state toward the pattern). At full
    // gain the stance hip imposed the pattern's progression on the body and fought
    // the sound leg's push (thigh -27 J, sound leg +35 J a stride at 1.2 m/s).
    const double a = p_.stance_hip_gain;
    const double q = thigh_.getOneQ(s, MobilizerQIndex(0)), u = thigh_.getOneU(s, MobilizerUIndex(0));
    return {q + a * (e.value - q), u + a * (e.d1 * rate - u), e.d2 * rate * rate};
  }
  return {e.value, e.d1 * rate, e.d2 * rate * rate};
}

double PersonElement::hipFeedForward(const State& s) const {
  const Vector& d = dv(s);
  if (d[kStanceP] == 0) return 0.0;
  const double u = (tau(s) / rig_.cycle_s - d[kStrideP]) / (p_.stance_extension_end_pct / 100.0);
  if (u <= 0 || u >= 1) return 0.0;
  // Extension (the thigh turning back, -): a half-sine bump.
  return -p_.stance_extension_nm_per_kg * rig_.body_weight_n / rig_.gravity_m_s2 * std::sin(M_PI * u);
}

void PersonElement::calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const {
  body_.applyBodyForce(s, SpatialVec(Vec3(0), soundForce(s)), body_forces);
}

void PersonElement::placeSoundFoot(State& s) const {
  // Half a stance ahead of the hip, and further for a faster body (the capture point).
  const Vec3 p = body_.getBodyOriginLocation(s), v = body_.getBodyOriginVelocity(s);
  const double x = p[0] + 0.5 * rig_.speed_mps * rig_.cycle_s * rig_.stance_fraction +
                   rig_.p.sound_leg_capture_s * (v[0] - rig_.speed_mps);
  const double y = terrain_.height(x);
  Vector& d = updDv(s);
  d[kFootX] = x;
  d[kFootY] = y;
  d[kSlope] = terrain_.slopeUnder(x);
  d[kStrikeAngleS] = std::atan2(p[0] - x, p[1] - y);
}

void PersonElement::start(State& s) const {
  // The run starts in prosthetic single support at tau = t (walk.start_pct), the
  // sound leg in swing: the prosthetic heel struck at stride 0's start.
  const double T = rig_.cycle_s;
  forces_.updZ(s)[z_] = s.getTime();
  Vector& d = updDv(s);
  d[kStrideP] = 0;  // walk.start_pct lies in stride 0; later strides come from events
  d[kStanceP] = 1;
  d[kStrikeTimeP] = d[kStrideP] * T;
  d[kStrikeAngleP] = psi_hs_ref_;
  d[kStateS] = 0;
}

void PersonElement::update(State& s) const {
  forces_.getMultibodySystem().realize(s, Stage::Velocity);
  const double t = s.getTime(), T = rig_.cycle_s, W = rig_.body_weight_n;
  const double load = footLoad(s);
  double phi = tau(s) / T - dv(s)[kStrideP];
  const double knee = -shank_.getOneQ(s, MobilizerQIndex(0)), knee_d = -shank_.getOneU(s, MobilizerUIndex(0));
  const double sound_load = soundForce(s)[1];
  Vector& d = updDv(s);
  // The prosthetic heel strike: its foot loaded again late in its swing.
  if (d[kStanceP] == 0 && phi > 0.7 && load > p_.prosthetic_strike_bw * W) {
    d[kStrideP] += 1;
    d[kStanceP] = 1;
    d[kStrikeTimeP] = t;
    d[kStrikeAngleP] = legAngle(s);
    d[kReleased] = d[kCaught] = 0;
    d[kWaitStart] = -1;
    d[kTimedOut] = 0;
    phi -= 1;  // the new stride's phase
  }
  const double since_p = t - d[kStrikeTimeP];
  // Sound toe-off: the weight has gone over to the prosthesis in the double
  // support that the prosthetic heel strike began.
  if (d[kStateS] == 1 && d[kStanceP] != 0 && d[kStrikeTimeS] < d[kStrikeTimeP] && load >= p_.sound_toe_off_bw * W &&
      since_p >= p_.sound_toe_off_delay_s) {
    d[kStateS] = 2;
    d[kToeOffTimeS] = t;
  } else if (d[kStateS] == 2 && t - d[kToeOffTimeS] >= p_.fade_s) {
    d[kStateS] = 0;
  }
  // Sound heel strike: the prosthetic leg has passed its angle at contralateral
  // contact, or the person's clock has reached it (a slow body steps anyway, short).
  if (d[kStateS] == 0 && d[kStanceP] != 0 && since_p >= p_.sound_strike_guard_fraction * T &&
      (legAngle(s) <= psi_contra_ref_ || phi >= rig_.p.sound_leg_offset_pct / 100.0)) {
    d[kStateS] = 1;
    d[kStrikeTimeS] = t;
    d[kStrikeTauS] = tau(s);
    d[kStrikesS] += 1;
    const double x = body_.getBodyOriginLocation(s)[0];
    if (d[kStrikesS] > 1 && t > d[kLastStrikeTS]) {
      const double e = rig_.speed_mps - (x - d[kLastStrikeXS]) / (t - d[kLastStrikeTS]);
      d[kPushI] = std::clamp(d[kPushI] + p_.push_ki_bw_per_mps * e, -p_.push_max_bw, p_.push_max_bw);
      d[kPush] = std::clamp(d[kPushI] + p_.push_kp_bw_per_mps * e, -p_.push_max_bw, p_.push_max_bw);
    }
    d[kLastStrikeXS] = x;
    d[kLastStrikeTS] = t;
    placeSoundFoot(s);
  }
  Vector& e = updDv(s);
  // The clock's waits: the release until the sound leg carries the body, the
  // catch until the knee has extended; each for a bounded time.
  const double wait_max = p_.wait_max_fraction * T;
  auto wait = [&](bool ready, int field) {
    if (ready || (e[kWaitStart] >= 0 && t - e[kWaitStart] >= wait_max)) {
      const bool timed_out = !ready;
      e[field] = 1;
      e[kWaitStart] = -1;
      return timed_out;
    }
    if (e[kWaitStart] < 0) e[kWaitStart] = t;
    return false;
  };
  if (e[kReleased] == 0 && e[kStanceP] != 0 && phi >= p_.release_wait_pct / 100.0) {
    const bool ready = e[kStateS] == 1 && ((sound_load >= 0.6 * W && load <= 0.25 * W) || load <= 0.1 * W);
    wait(ready, kReleased);
  } else if (e[kReleased] != 0 && e[kCaught] == 0 && phi >= p_.catch_wait_pct / 100.0) {
    const bool ready = knee < catch_knee_rad_ && knee_d <= 0;
    if (wait(ready, kCaught)) e[kTimedOut] = 1;
  }
  // The prosthetic foot off the ground after the release: its swing.
  if (e[kStanceP] != 0 && e[kReleased] != 0 && load < 0.5 * p_.prosthetic_strike_bw * W) e[kStanceP] = 0;
}

}  // namespace mrknee::biomech
