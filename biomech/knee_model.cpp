#include "biomech/knee_model.h"

#include <cmath>

#include "base/errors.h"
#include "biomech/controller_registry.h"
#include "biomech/fixed_step.h"
#include "biomech/grf_data.h"

namespace mrknee::biomech {

using namespace SimTK;

namespace {

// The hip angle as a function of time, with its exact first and second
// derivatives (Level Position); locked when the scenario holds the thigh still.
class HipMotion : public Motion::Custom::Implementation {
 public:
  explicit HipMotion(const KneeModel& model) : model_(model) {}
  Motion::Level getLevel(const State&) const override { return Motion::Position; }
  // On the bench the hip is a pin (q = theta1); walking it is planar (theta1, x, y).
  void calcPrescribedPosition(const State& s, int nq, Real* q) const override {
    q[0] = at(s.getTime()).value;
    if (nq == 3) {
      const PathPoint p = model_.hipPath(s.getTime());
      q[1] = p.x, q[2] = p.y;
    }
  }
  void calcPrescribedPositionDot(const State& s, int nq, Real* qd) const override {
    qd[0] = at(s.getTime()).d1;
    if (nq == 3) {
      const PathPoint p = model_.hipPath(s.getTime());
      qd[1] = p.x_d, qd[2] = p.y_d;
    }
  }
  void calcPrescribedPositionDotDot(const State& s, int nq, Real* qdd) const override {
    qdd[0] = at(s.getTime()).d2;
    if (nq == 3) {
      const PathPoint p = model_.hipPath(s.getTime());
      qdd[1] = p.x_dd, qdd[2] = p.y_dd;
    }
  }

 private:
  // Simbody asks for q, q' and q'' at the same time in three realize stages; the
  // Fourier series is evaluated once per time. A memo of a pure function of t:
  // it changes no result, only the cost.
  const gaits::FourierSeries::Eval& at(double t) const {
    if (t != memo_t_) {
      memo_ = model_.hipDriveThigh(t);
      memo_t_ = t;
    }
    return memo_;
  }
  const KneeModel& model_;
  mutable double memo_t_ = NAN;
  mutable gaits::FourierSeries::Eval memo_{};
};

Body::Rigid segmentBody(const SegmentParams& p) {
  // Planar model: only Izz matters; a uniform inertia about the COM is valid.
  const Vec3 com(0, -p.com_m, 0);
  const Inertia about_origin = Inertia(p.inertia_kgm2).shiftFromMassCenter(com, p.mass_kg);
  return Body::Rigid(MassProperties(p.mass_kg, com, about_origin));
}

// Sends the command to the MR damper (a current) or to the ideal actuator (the torque).
class DamperPort : public controllers::ActuatorPort {
 public:
  explicit DamperPort(const actuators::MrDamperElement& d) : d_(d) {}
  void hold(State& s, const controllers::ControlOutput& out) const override { d_.setCommand(s, out.current_cmd_a); }

 private:
  const actuators::MrDamperElement& d_;
};

class IdealTorquePort : public controllers::ActuatorPort {
 public:
  explicit IdealTorquePort(const KneeTorqueElement& k) : k_(k) {}
  void hold(State& s, const controllers::ControlOutput& out) const override {
    k_.holdTorque(s, std::isnan(out.desired_torque_nm) ? 0.0 : out.desired_torque_nm);
  }

 private:
  const KneeTorqueElement& k_;
};

}  // namespace

std::unique_ptr<actuators::BpnnInverse> makeBpnn(const Scenario& s) {
  actuators::BpnnConfig cfg;
  if (s.controller.bpnn_hidden > 0) cfg.hidden = s.controller.bpnn_hidden;
  cfg.seed = static_cast<unsigned>(s.controller.bpnn_seed);
  const controllers::NominalModel nominal = nominalModel(s);
  return std::make_unique<actuators::BpnnInverse>(actuators::BpnnInverse::trainOrLoad(
      nominal.damper.law, nominal.damper.i_max_a, cfg, actuators::defaultBpnnCacheDir()));
}

std::unique_ptr<controllers::ControlLaw> makeControlLaw(const Scenario& s, const controllers::InverseModel& inverse) {
  const ControllerEntry* entry = findController(s.controller.type);
  if (!entry) throw InputError("key controller.type: unknown controller " + s.controller.type);
  return entry->make(s, nominalModel(s), inverse);
}

KneeModel::KneeModel(const Scenario& input, controllers::SampleObserver* observer, const controllers::ControlLaw* law)
    : KneeModel(describeUnchecked(input), observer, law) {}  // idempotent on a resolved scenario

KneeModel::KneeModel(std::shared_ptr<const ModelDescription> model, controllers::SampleObserver* observer,
                     const controllers::ControlLaw* law)
    : model_(std::move(model)),
      scenario_(model_->scenario),
      reference_(std::make_unique<gaits::GaitReference>(model_->gait, scenario_.gait.cycle_s)),
      bpnn_(scenario_.controller.inverse == "bpnn" ? makeBpnn(scenario_) : nullptr),
      law_(makeControlLaw(scenario_, controllers::InverseModel{bpnn_.get()})),
      matter_(system_),
      forces_(system_),
      gravity_(forces_, matter_, -YAxis, scenario_.gravity_m_s2) {
  const Scenario& scenario = scenario_;
  if (scenario.mode == Mode::Walk) walk_thigh_ = std::make_unique<ProstheticThigh>(scenario, *reference_);
  // Thigh frame: origin at the hip, y up along the segment; the pin's angle is
  // theta1. Shank frame: origin at the knee C; the knee pin's angle is theta2 - theta1.
  if (scenario.mode == Mode::Swing) {
    thigh_ = MobilizedBody::Planar(matter_.Ground(), Transform(), segmentBody(scenario.thigh), Transform());
  } else if (scenario.mode == Mode::Walk) {
    // The rest of the body on a free planar hip, and the thigh's hip point on
    // another (the socket's compliance joins them); the carrier is massless, its
    // inertia is the prescribed thigh's.
    body_ = MobilizedBody::Translation(matter_.Ground(), Transform(),
                                       Body::Rigid(MassProperties(scenario.rig.body_mass_kg, Vec3(0), Inertia(0))),
                                       Transform());
    carrier_ = MobilizedBody::Translation(matter_.Ground(), Transform(), Body::Massless(), Transform());
    thigh_ = MobilizedBody::Pin(carrier_, Transform(), segmentBody(scenario.thigh), Transform());
  } else {
    thigh_ = MobilizedBody::Pin(matter_.Ground(), Transform(), segmentBody(scenario.thigh), Transform());
  }
  shank_ = MobilizedBody::Pin(thigh_, Transform(Vec3(0, -scenario.thigh.length_m, 0)), segmentBody(scenario.shank),
                              Transform());
  if (torqueDrivenHip()) {
    const WalkParams& w = scenario.walk;
    // The person's target when it keeps its own clock (created with the rig, below), else the clock's.
    auto target = [this](const State& s) { return person_ ? person_->thighTarget(s) : walk_thigh_->at(s.getTime()); };
    auto feed_forward = [this](const State& s) { return person_ ? person_->hipFeedForward(s) : 0.0; };
    auto* drive = new HipDriveElement(thigh_, target, feed_forward,
                                      {w.hip_stiffness_nm_per_rad, w.hip_damping_nms_per_rad, w.hip_strength_nm});
    Force::Custom(forces_, drive);
    hip_drive_ = drive;
  } else {
    Motion::Custom(thigh_, new HipMotion(*this));
  }
  if (scenario.knee_stops.enabled) {
    const KneeStops& ks = scenario.knee_stops;
    // The knee pin's q is -flexion, so the extension stop is its upper bound.
    knee_stop_ = Force::MobilityLinearStop(forces_, shank_, MobilizerQIndex(0), ks.stiffness_nm_per_rad,
                                           ks.dissipation_s_per_rad, -ks.flexion_rad, -ks.extension_rad);
  }

  const geometry::Stations st = geometry::stationsOf(scenario.linkage);
  const Vec3 station_b(st.b_thigh.x(), -scenario.thigh.length_m + st.b_thigh.y(), 0);
  const Vec3 station_d(st.d_shank.x(), st.d_shank.y(), 0);
  // The ideal actuator replaces the damper: the knee then feels only what the law asks for.
  actuators::DamperParams damper_params = scenario.damper;
  if (scenario.damper_force_scale != 1.0) actuators::scaleDamperForces(damper_params, scenario.damper_force_scale);
  const bool ideal = scenario.controller.actuator != Actuator::MrDamper;
  if (ideal) damper_params.enabled = false;
  // The fixed-step path takes the coil current in closed form (fixed_step.h).
  const actuators::CoilModel coil =
      fixedSchemeOf(scenario.sim.integrator) ? actuators::CoilModel::ClosedForm : actuators::CoilModel::State;
  auto* damper = new actuators::MrDamperElement(forces_, thigh_, station_b, shank_, station_d, damper_params, coil);
  Force::Custom(forces_, damper);
  damper_ = damper;
  if (scenario.mode != Mode::Bench) setUpWalking();
  const double max_damping =
      scenario.controller.actuator == Actuator::IdealDamper ? scenario.controller.ideal_damper_max_nms_per_rad : 0.0;
  auto* knee_torque = new KneeTorqueElement(forces_, shank_, scenario.disturbance, max_damping);
  Force::Custom(forces_, knee_torque);
  knee_torque_ = knee_torque;
  auto* memory = new controllers::ControllerMemoryElement(forces_);
  Force::Custom(forces_, memory);
  memory_ = memory;
  if (ideal)
    port_ = std::make_unique<IdealTorquePort>(*knee_torque_);
  else
    port_ = std::make_unique<DamperPort>(*damper_);

  controllers::SampledControllerParts parts{1.0 / scenario.controller.rate_hz,
                                            law ? law : law_.get(),
                                            scenario.sensor,
                                            reference_.get(),
                                            [this](State& s) { return thighTruth(s); },
                                            port_.get(),
                                            memory_,
                                            shank_,
                                            observer,
                                            scenario.controller.lag_compensation ? nominalModel(scenario).damper.tau_s : 0.0,
                                            scenario.damper.i_max_a,
                                            damper_};
  if (scenario.mode == Mode::Walk) {
    if (scenario.walk.person == Person::State) parts.clock = [this](const State& s) { return referenceClock(s); };
    parts.body_weight_n = bodyWeight(scenario);
    parts.load_sensor = scenario.load_sensor;
    parts.walk = [this](State& s) {
      // An accelerometer reads the hip's acceleration: the state's, at this instant.
      system_.realize(s, Stage::Acceleration);
      const Vec3 a = carrier_.getBodyOriginAcceleration(s);
      const PylonLoad l = pylonLoad(s);
      return controllers::WalkTruth{a[0], a[1], l.axial_n, l.moment_nm};
    };
  }
  auto* controller = new controllers::SampledController(parts);
  system_.addEventHandler(controller);
  controller_ = controller;
  system_.realizeTopology();
}

void KneeModel::setUpWalking() {
  const Scenario& sc = scenario_;
  terrain_ = std::make_unique<TerrainProfile>(sc.terrain);
  const Vec3 ankle(0, -sc.shank.length_m, 0);
  std::vector<ContactSphere> spheres{
      {ankle + Vec3(sc.foot.heel_m.x(), sc.foot.heel_m.y(), 0), sc.foot.radius_m, "heel"},
      {ankle + Vec3(sc.foot.toe_m.x(), sc.foot.toe_m.y(), 0), sc.foot.radius_m, "toe"}};
  auto* foot = new FootContactElement(forces_, shank_, spheres, *terrain_, sc.contact);
  Force::Custom(forces_, foot);
  foot_ = foot;
  path_ = std::make_unique<HipPath>(walkingHipPath(sc, *reference_, *terrain_));
  if (sc.mode == Mode::Walk) setUpRig();
}

void KneeModel::setUpRig() {
  const Scenario& sc = scenario_;
  rig_ = RigSetup{sc.rig, sc.gait.cycle_s, sc.walk.speed_mps, measuredStanceFraction(sc.walk.speed_mps),
                  bodyWeight(sc), sc.gait.toe_off_pct / 100.0, sc.gravity_m_s2};
  const bool state_person = sc.walk.person == Person::State;
  if (state_person) rig_.p.regulator = "height";  // speed from placement and push-off (person.h)
  auto* socket = new SocketElement(body_, carrier_, sc.rig);
  Force::Custom(forces_, socket);
  socket_ = socket;
  std::function<double(const State&)> sound_power;
  if (state_person) {
    auto* person = new PersonElement(forces_, body_, thigh_, shank_, rig_, *path_, *terrain_, *foot_, *walk_thigh_,
                                     sc.contact.friction, sc.shank.length_m, sc.rig.person);
    Force::Custom(forces_, person);
    person_ = person;
    auto* sampler = new PersonSampler(*person, sc.rig.person.sample_s);
    system_.addEventHandler(sampler);
    person_sampler_ = sampler;
    sound_power = [person](const State& s) { return person->soundPower(s); };
  } else {
    auto* sound = new SoundLegElement(forces_, body_, rig_, *path_, *terrain_, sc.contact.friction);
    Force::Custom(forces_, sound);
    sound_leg_ = sound;
    auto* stepper = new SoundLegStepper(*sound);
    system_.addEventHandler(stepper);
    sound_leg_stepper_ = stepper;
    sound_power = [sound](const State& s) { return sound->power(s); };
  }
  auto* regulator = new HipRegulatorElement(body_, rig_, *path_);
  if (person_) regulator->setGaitClock([p = person_](const State& s) { return p->tau(s); });
  Force::Custom(forces_, regulator);
  regulator_ = regulator;
  const actuators::MrDamperElement* damper = damper_;
  WorkSources src{&matter_, thigh_, shank_, socket, sound_power, regulator, foot_,
                  knee_stop_.isEmptyHandle() ? nullptr : &knee_stop_,
                  [damper](const State& s) {
                    const actuators::DamperReading d = damper->read(s);
                    return -d.force_n * d.velocity_m_s;  // the force resists lengthening
                  },
                  nullptr,
                  // Created after the rig (the forces' order is the bench's): read through this.
                  [this](const State& s) { return knee_torque_->power(s); }};
  if (const HipDriveElement* drive = hip_drive_) src.hip_drive_power = [drive](const State& s) { return drive->power(s); };
  auto* ledger = new WorkLedger(forces_, src);
  Force::Custom(forces_, ledger);
  ledger_ = ledger;
}

PathPoint KneeModel::hipPath(double t) const { return path_ ? path_->at(t) : PathPoint{}; }

const ScheduledEventHandler* KneeModel::rigEvents() const {
  if (person_sampler_) return person_sampler_;
  return sound_leg_stepper_;
}

Vec3 KneeModel::soundLegForce(const State& s) const {
  if (person_) return person_->soundForce(s);
  return sound_leg_ ? sound_leg_->force(s) : Vec3(0);
}

KneeModel::SoundFoot KneeModel::soundFoot(const State& s) const {
  if (person_) return {person_->soundFoot(s), person_->soundInStance(s)};
  if (sound_leg_) return {sound_leg_->footAnchor(s), sound_leg_->inStance(s)};
  return {Vec2(NAN, NAN), false};
}

controllers::ReferenceClock KneeModel::referenceClock(const State& s) const {
  if (person_) return {person_->tau(s), person_->tauRate(s)};
  return {s.getTime(), 1.0};
}

PathPoint KneeModel::hipPathUnderHip(const State& s) const {
  if (body_.isEmptyHandle()) return hipPath(s.getTime());
  return path_->over(body_.getBodyOriginLocation(s)[0], body_.getBodyOriginVelocity(s)[0], s.getTime());
}

gaits::FourierSeries::Eval KneeModel::hipDriveThigh(double t) const {
  if (scenario_.hip.motion == "locked") return {scenario_.hip.locked_rad, 0, 0};
  if (walk_thigh_) return walk_thigh_->at(t);
  return reference_->thighAt(t);
}

bool KneeModel::torqueDrivenHip() const {
  return scenario_.mode == Mode::Walk && (scenario_.walk.hip_drive == HipDrive::Torque || scenario_.walk.person == Person::State);
}

gaits::FourierSeries::Eval KneeModel::thighTruth(State& s) const {
  if (!hip_drive_) return hipDriveThigh(s.getTime());
  // A free thigh: its state, and the acceleration the IMU's gyro differentiates.
  system_.realize(s, Stage::Acceleration);
  return {thigh_.getOneQ(s, MobilizerQIndex(0)), thigh_.getOneU(s, MobilizerUIndex(0)),
          thigh_.getOneUDot(s, MobilizerUIndex(0))};
}

double KneeModel::thighAngle(const State& s) const { return thigh_.getOneQ(s, MobilizerQIndex(0)); }
double KneeModel::kneeFlexion(const State& s) const { return -shank_.getOneQ(s, MobilizerQIndex(0)); }
double KneeModel::kneeFlexionRate(const State& s) const { return -shank_.getOneU(s, MobilizerUIndex(0)); }

KneeModel::GroundReaction KneeModel::groundReaction(const State& s) const {
  GroundReaction g{Vec3(0), Vec3(0), 0.0};
  if (!foot_) return g;
  for (int i = 0; i < foot_->sphereCount(); ++i) {
    const FootContactElement::Reading r = foot_->read(s, i);
    if (r.normal_force_n <= 0) continue;
    g.force += r.force;
    g.moment_about_knee_z += cross(r.contact_point - shank_.getBodyOriginLocation(s), r.force)[2];
    g.cop += r.force[1] * r.contact_point;
  }
  if (g.force[1] > 0) g.cop /= g.force[1];
  return g;
}

KneeModel::PylonLoad KneeModel::pylonLoad(const State& s) const {
  // The pylon sensor sits between knee and foot; the foot is lumped into the
  // shank, so it reads the ground reaction: along the pylon (up the shank's y
  // axis) and its moment about the knee axis, flexion positive (a reaction
  // behind the knee turns the shank backward, -z).
  const GroundReaction g = groundReaction(s);
  const Vec3 up = shank_.getBodyRotation(s) * Vec3(0, 1, 0);
  return {dot(g.force, up), -g.moment_about_knee_z};
}

double bodyWeight(const Scenario& sc) {
  return (sc.rig.body_mass_kg + sc.thigh.mass_kg + sc.shank.mass_kg) * sc.gravity_m_s2;
}

Vec3 KneeModel::hipLocation(const State& s) const {
  return carrier_.isEmptyHandle() ? thigh_.getBodyOriginLocation(s) : body_.getBodyOriginLocation(s);
}

State KneeModel::initialWalkState(double t0) const {
  // A consistent loaded state in single support: the body on its nominal path at
  // the nominal speed, the socket compressed by the body's weight, the knee on
  // its reference, and the leg lowered until its lowest sphere carries the whole
  // weight at the Hertz depth, (W / k)^(2/3).
  State s = system_.getDefaultState();
  s.setTime(t0);
  const PathPoint nom = path_->at(t0);
  const gaits::JointReference ref = reference_->at(t0);
  const double w_body = scenario_.rig.body_mass_kg * scenario_.gravity_m_s2;
  const double squeeze = w_body / scenario_.rig.socket_stiffness_n_per_m;
  // A straight stance leg starts on its extension stop.
  const bool straight = scenario_.walk.stance_thigh == "leg-line";
  shank_.setOneQ(s, MobilizerQIndex(0), straight ? -scenario_.knee_stops.extension_rad : -ref.knee);
  shank_.setOneU(s, MobilizerUIndex(0), straight ? 0.0 : -ref.knee_d);
  if (hip_drive_) {
    const gaits::FourierSeries::Eval th = walk_thigh_->at(t0);
    thigh_.setOneQ(s, MobilizerQIndex(0), th.value);
    thigh_.setOneU(s, MobilizerUIndex(0), th.d1);
  }
  auto place = [&](double y_hip) {
    body_.setQToFitTranslation(s, Vec3(nom.x, y_hip - squeeze, 0));
    carrier_.setQToFitTranslation(s, Vec3(nom.x, y_hip, 0));
    body_.setUToFitLinearVelocity(s, Vec3(nom.x_d, nom.y_d, 0));
    carrier_.setUToFitLinearVelocity(s, Vec3(nom.x_d, nom.y_d, 0));
    system_.realize(s, Stage::Time);
    system_.prescribeQ(s);
    system_.realize(s, Stage::Position);
    system_.prescribeU(s);
    system_.realize(s, Stage::Velocity);
  };
  place(nom.y + squeeze);
  double gap = INFINITY;
  for (int i = 0; i < foot_->sphereCount(); ++i) gap = std::min(gap, foot_->read(s, i).gap_m);
  const double depth = std::pow(bodyWeight(scenario_) / scenario_.contact.stiffness_n_per_m15, 2.0 / 3.0);
  place(nom.y + squeeze - gap - depth);
  damper_->startInternalState(s);
  if (person_) person_->start(s);
  else sound_leg_->start(s);
  return s;
}

State KneeModel::initialState(double t0, const State* carry) const {
  if (scenario_.mode == Mode::Walk) return initialWalkState(t0);
  // A carried state keeps the controller's memory and the coil current of the
  // stride before; the mechanical state starts on the reference again.
  State s = carry ? *carry : system_.getDefaultState();
  s.setTime(t0);
  const gaits::JointReference ref = reference_->at(t0);
  // The knee starts on its reference flexion (plus the scenario's offset), whatever the hip does.
  const double offset = carry ? 0.0 : scenario_.initial_knee_offset_rad;
  shank_.setOneQ(s, MobilizerQIndex(0), -(ref.knee + offset));
  shank_.setOneU(s, MobilizerUIndex(0), -ref.knee_d);
  system_.realize(s, Stage::Time);
  system_.prescribeQ(s);
  system_.realize(s, Stage::Position);
  system_.prescribeU(s);
  system_.realize(s, Stage::Velocity);
  if (!carry) damper_->startInternalState(s);  // a carried stride keeps the damper's history
  // The first command is the controller's sample at t0, which the
  // PeriodicEventHandler takes when the TimeStepper is initialised.
  return s;
}

}  // namespace mrknee::biomech
