#include "biomech/run.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>

#include "base/errors.h"
#include "base/units.h"
#include "biomech/fixed_step.h"
#include "biomech/knee_model.h"
#include "controllers/external_law.h"

namespace mrknee::biomech {

using namespace SimTK;

namespace {

// Turns each controller sample into a row, and watches the stroke.
class Recorder : public controllers::SampleObserver {
 public:
  Recorder(const Scenario& s, RunResult& out) : scenario_(s), out_(out), stations_(geometry::stationsOf(s.linkage)) {}
  void attach(const KneeModel* model) { model_ = model; }

  bool onSample(const State& s, const controllers::Measurement& m, const controllers::ControlOutput& c) override {
    const double t = s.getTime();
    const double thigh = model_->thighAngle(s), knee = model_->kneeFlexion(s);
    // The reference at the gait clock: the person's own when it keeps one (person.h).
    const double tau = model_->person() ? model_->referenceClock(s).time_s : t;
    const double knee_ref = model_->reference().at(tau).knee;
    const actuators::DamperReading d = model_->damper().read(s);
    const double arm = geometry::damperKinematics(stations_, knee).moment_arm_m;
    SampleRow r{t,
                model_->reference().gaitPercent(tau),
                thigh * kDegPerRad,
                (thigh - knee) * kDegPerRad,
                knee * kDegPerRad,
                knee_ref * kDegPerRad,
                (knee - knee_ref) * kDegPerRad,
                c.current_cmd_a,
                d.current_a,
                d.length_m * 1e3,
                d.velocity_m_s * 1e3,
                d.force_n,
                d.force_n * arm + model_->kneeTorque().appliedTorque(s),
                c.desired_torque_nm,
                c.sliding_surface,
                c.saturated};
    out_.rows.push_back(r);
    if (model_->ledger()) {
      if (!recordWalk(s, m)) return false;
    } else if (model_->foot()) {
      watchFoot(s, t, r.gait_percent);
    }
    if (!std::isfinite(knee) || !std::isfinite(model_->kneeFlexionRate(s)) || !std::isfinite(d.current_a)) {
      fail(t, "the state is not finite (knee " + std::to_string(knee * kDegPerRad) + " deg)");
      return false;
    }
    return watchStroke(t, r.gait_percent, d.length_m);
  }

 private:
  // Whole-cycle walking: the rig's state beside the row. A body that has dropped
  // twice the fall threshold below its path has fallen: the run ends there.
  bool recordWalk(const State& s, const controllers::Measurement& m) {
    const KneeModel& k = *model_;
    const Vec3 hip = k.hipLocation(s);
    const PathPoint nom = k.hipPathUnderHip(s);  // the fall test: below the path over the terrain under the hip
    const KneeModel::GroundReaction g = k.groundReaction(s);
    const KneeModel::PylonLoad load = k.pylonLoad(s);
    const FootContactElement& foot = *k.foot();
    const auto heel = foot.read(s, 0), toe = foot.read(s, 1);
    auto slip_rate = [&](const FootContactElement::Reading& r) {
      if (r.normal_force_n <= 0) return 0.0;
      const Vec3 v = k.shank().findStationVelocityInGround(s, k.shank().findStationAtGroundPoint(s, r.contact_point));
      return dot(v, Vec3(-r.normal[1], r.normal[0], 0));  // along the surface
    };
    WalkRow w{};
    w.hip_x_m = hip[0];
    w.hip_y_m = hip[1];
    w.hip_nominal_y_m = nom.y;
    w.grf_x_n = g.force[0];
    w.grf_y_n = g.force[1];
    w.cop_x_m = g.cop[0];
    w.cop_y_m = g.cop[1];
    w.pylon_load_n = load.axial_n;
    w.pylon_moment_nm = load.moment_nm;
    w.gait_event = m.gait_event;
    w.heel_gap_m = heel.gap_m;
    w.toe_gap_m = toe.gap_m;
    w.heel_force_n = heel.normal_force_n;
    w.toe_force_n = toe.normal_force_n;
    w.heel_slip_rate_m_s = slip_rate(heel);
    w.toe_slip_rate_m_s = slip_rate(toe);
    w.knee_rate_rad_s = k.kneeFlexionRate(s);
    w.sound_leg_fy_n = k.soundLegForce(s)[1];
    const KneeModel::SoundFoot sound = k.soundFoot(s);
    w.sound_foot_x_m = sound.at[0];
    w.sound_foot_y_m = sound.at[1];
    w.sound_stance = sound.stance;
    for (int c = 0; c < static_cast<int>(WorkChannel::Count); ++c)
      w.work_j[c] = k.ledger()->work(s, static_cast<WorkChannel>(c));
    w.mechanical_energy_j = k.matter().calcKineticEnergy(s) + k.gravity().calcPotentialEnergyContribution(s);
    w.socket_energy_j = k.socket()->calcPotentialEnergy(s);
    w.contact_energy_j = foot.elasticEnergy(s);
    w.stop_energy_j = k.kneeStop().isEmptyHandle() ? 0.0 : k.kneeStop().calcPotentialEnergyContribution(s);
    // The cause extension-timeout (run.h): the person's terminal catch gave up waiting for the knee.
    w.extension_timeout = k.person() && k.person()->extensionTimedOut(s);
    w.tau_s = k.person() ? k.person()->tau(s) : NAN;
    out_.walk_rows.push_back(w);
    if (hip[1] < nom.y - 2 * scenario_.walk.fall_drop_m) {
      fell_at_ = s.getTime();
      fail(s.getTime(), "the body fell: the hip is " + std::to_string((nom.y - hip[1]) * 1e3) +
                            " mm below its path (twice walk.fall_drop_mm)");
      return false;
    }
    return true;
  }

 public:
  std::optional<double> fell_at_;  // the time of the fall that ended the run

 private:
  // Walking: clearance, trips and the heel strike, stride by stride. A stride's
  // swing starts with the foot perhaps still on the ground (a rigid ankle at
  // toe-off); contacts count once the foot has cleared it.
  void watchFoot(const State& s, double t, double pct) {
    const FootFrameReading f = readFoot(s);
    const double T = scenario_.gait.cycle_s;
    const int stride = static_cast<int>(std::floor(t / T + 1e-9 - scenario_.walk.toe_off_pct / 100.0));
    if (stride != stride_) {
      stride_ = stride;
      cleared_ = false;
      struck_ = false;
    }
    const double t_hs = (stride + 1) * T, window = scenario_.walk.heel_strike_window_pct / 100.0 * T;
    const bool evaluated = stride >= scenario_.sim.cycles - scenario_.sim.eval_cycles;
    if (!cleared_) {
      cleared_ = f.heel_gap > 0 && f.toe_gap > 0;
      if (!cleared_) return;
    }
    if (!walk_) walk_.emplace();
    if (!struck_ && t < t_hs - window) {
      if (evaluated && f.toe_gap < walk_->min_toe_clearance_mm * 1e-3) {
        walk_->min_toe_clearance_mm = f.toe_gap * 1e3;
        walk_->min_toe_clearance_pct = pct;
        walk_->min_toe_clearance_x_m = f.toe_x;
      }
      if (evaluated) walk_->min_heel_clearance_mm = std::min(walk_->min_heel_clearance_mm, f.heel_gap * 1e3);
      for (const auto& [force, name, x] : {std::tuple{f.heel_force, "heel", f.heel_x}, std::tuple{f.toe_force, "toe", f.toe_x}})
        if (force > 1.0 && (trip_stride_ != stride || trip_where_ != name)) {
          trip_stride_ = stride;
          trip_where_ = name;
          if (evaluated) walk_->trips.push_back({t, pct, x, name});
        }
      return;
    }
    if (!struck_ && f.heel_force + f.toe_force > 1.0) {  // the heel strike
      struck_ = true;
      if (evaluated) {
        walk_->heel_struck = true;
        walk_->heel_strike_time_s = t;
        walk_->heel_strike_knee_velocity_deg_s = model_->kneeFlexionRate(s) * kDegPerRad;
        walk_->heel_strike_x_m = f.heel_x;
        walk_->heel_strike_heel_y_m = f.heel_y;
        walk_->heel_strike_ground_y_m = model_->terrain()->height(f.heel_x);
        walk_->peak_contact_force_n = 0;
      }
    }
    if (struck_ && evaluated && t <= walk_->heel_strike_time_s + scenario_.walk.after_heel_strike_s)
      walk_->peak_contact_force_n = std::max(walk_->peak_contact_force_n, f.heel_force + f.toe_force);
  }
  struct FootFrameReading {
    double heel_gap, toe_gap, heel_force, toe_force, heel_x, toe_x, heel_y;
  };
  FootFrameReading readFoot(const State& s) const {
    const FootContactElement& foot = *model_->foot();
    const auto heel = foot.read(s, 0), toe = foot.read(s, 1);
    const Vec3 hx = model_->shank().findStationLocationInGround(s, foot.sphere(0).station);
    const Vec3 tx = model_->shank().findStationLocationInGround(s, foot.sphere(1).station);
    return {heel.gap_m, toe.gap_m, heel.normal_force_n, toe.normal_force_n, hx[0], tx[0], hx[1]};
  }

 public:
  std::optional<WalkMetrics> walk_;

 private:
  int stride_ = -1, trip_stride_ = -1;
  std::string trip_where_;
  bool cleared_ = false, struck_ = false;

  bool watchStroke(double t, double pct, double length_m) {
    const auto& dp = scenario_.damper;
    const char* limit = length_m < dp.length_min_m ? "min" : length_m > dp.length_max_m ? "max" : nullptr;
    if (!limit) {
      beyond_ = false;
      return true;
    }
    if (!beyond_) out_.stroke_events.push_back({t, pct, length_m * 1e3, limit});
    beyond_ = true;
    if (scenario_.stroke_limit != "error") return true;
    std::ostringstream o;
    o << "damper length " << length_m * 1e3 << " mm is beyond its stroke limit (" << limit << ' '
      << (limit[1] == 'i' ? dp.length_min_m : dp.length_max_m) * 1e3 << " mm)";
    fail(t, o.str());
    return false;
  }
  void fail(double t, const std::string& what) {
    std::ostringstream o;
    o << "at t = " << t << " s (" << model_->reference().gaitPercent(t) << " % of the cycle): " << what;
    out_.complete = false;
    out_.failure = o.str();
  }

  const Scenario& scenario_;
  RunResult& out_;
  geometry::Stations stations_;
  const KneeModel* model_ = nullptr;
  bool beyond_ = false;
};

// Simbody's error-controlled integrators; RK-Merson also stands by, unused, for the fixed-step schemes.
std::unique_ptr<SimTK::Integrator> makeIntegrator(IntegratorKind kind, const MultibodySystem& sys) {
  switch (kind) {
    case IntegratorKind::Rk3: return std::make_unique<RungeKutta3Integrator>(sys);
    case IntegratorKind::RkFeldberg: return std::make_unique<RungeKuttaFeldbergIntegrator>(sys);
    case IntegratorKind::Verlet: return std::make_unique<VerletIntegrator>(sys);
    case IntegratorKind::Cpodes: return std::make_unique<CPodesIntegrator>(sys);
    default: return std::make_unique<RungeKuttaMersonIntegrator>(sys);
  }
}

// An outside controller (controllers/external_law.h) raised, returned NaN or an error status.
std::string controllerFailure(double t, const std::exception& e) {
  std::ostringstream o;
  o << "at t = " << t << " s: the controller failed: " << e.what();
  return o.str();
}

}  // namespace

RunResult run(const Scenario& input) { return run(describe(input)); }

RunResult run(const Scenario& input, const controllers::ControlLaw* law) { return run(describe(input), law); }

RunResult run(std::shared_ptr<const ModelDescription> description, const controllers::ControlLaw* law) {
  const Scenario& scenario = description->scenario;
  RunResult out;
  out.model = description;
  const double duration = scenario.sim.cycles * scenario.gait.cycle_s;
  out.rows.reserve(static_cast<size_t>(duration * scenario.controller.rate_hz) + 2);
  if (scenario.mode == Mode::Walk) out.walk_rows.reserve(out.rows.capacity());
  Recorder recorder(scenario, out);
  KneeModel model(description, &recorder, law);
  recorder.attach(&model);
  if (model.bpnn()) out.bpnn = model.bpnn()->report();

  const auto t0 = std::chrono::steady_clock::now();
  // The bench and walk are one interval up to `duration` (walk from walk.start_pct,
  // whole strides). Swing replays each stride's swing, from toe-off (on the reference)
  // to just past heel strike; the controller's memory and coil current carry over.
  std::vector<std::pair<double, double>> intervals;
  const double T = scenario.gait.cycle_s;
  if (scenario.mode == Mode::Walk) {
    intervals.push_back({scenario.walk.start_pct / 100.0 * T, duration});
  } else if (scenario.mode == Mode::Swing) {
    for (int k = 0; k < scenario.sim.cycles; ++k)
      intervals.push_back({(k + scenario.walk.toe_off_pct / 100.0) * T, (k + 1) * T + scenario.walk.after_heel_strike_s});
  } else {
    intervals.push_back({0.0, duration});
  }
  const std::optional<FixedScheme> fixed = fixedSchemeOf(scenario.sim.integrator);
  auto integ = makeIntegrator(scenario.sim.integrator, model.system());
  integ->setAccuracy(scenario.sim.accuracy);
  integ->setMaximumStepSize(1.0 / scenario.controller.rate_hz);
  State carried;
  for (size_t i = 0; i < intervals.size() && out.complete; ++i) {
    if (fixed) {
      State s = model.initialState(intervals[i].first, i ? &carried : nullptr);
      FixedStepStats stats;
      try {
        integrateFixed(model, *fixed, scenario.sim.fixed_step_s, intervals[i].second, s, stats);
      } catch (const controllers::ExternalControllerError& e) {
        out.complete = false;
        out.failure = controllerFailure(s.getTime(), e);
      } catch (const std::exception& e) {
        out.complete = false;
        std::ostringstream o;
        o << "at t = " << s.getTime() << " s: the fixed-step integration failed: " << e.what();
        out.failure = o.str();
      }
      out.simulated_s += s.getTime() - intervals[i].first;
      out.integrator_steps += stats.steps;
      out.realizations += stats.realizations;
      carried = s;
      continue;
    }
    // The PeriodicEventHandler takes its first sample, at the start, when the
    // stepper is initialised; an interval ends before the sample at its end.
    const State start = model.initialState(intervals[i].first, i ? &carried : nullptr);
    TimeStepper stepper(model.system(), *integ);
    integ->resetAllStatistics();
    stepper.initialize(start);
    try {
      stepper.stepTo(intervals[i].second);
    } catch (const controllers::ExternalControllerError& e) {
      out.complete = false;
      out.failure = controllerFailure(stepper.getState().getTime(), e);
    } catch (const std::exception& e) {
      // Simbody throws when the integrator fails (step size underflow, NaN).
      out.complete = false;
      std::ostringstream o;
      o << "at t = " << stepper.getState().getTime() << " s: the integrator failed: " << e.what();
      out.failure = o.str();
    }
    out.simulated_s += stepper.getState().getTime() - intervals[i].first;
    // Statistics of this interval (reset above), added up.
    out.integrator_steps += integ->getNumStepsTaken();
    out.realizations += integ->getNumRealizations();
    out.step_failures += integ->getNumErrorTestFailures();
    carried = stepper.getState();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (scenario.mode == Mode::Swing) out.walk = recorder.walk_ ? *recorder.walk_ : WalkMetrics{};
  if (out.complete && !out.rows.empty()) out.metrics = computeMetrics(scenario, out.rows);
  if (scenario.mode == Mode::Walk && !out.rows.empty()) {
    out.gait = computeWalkSummary(scenario, out.rows, out.walk_rows, recorder.fell_at_);
    // The fall's message names its knee cause (walk_failures.h).
    if (const FailureEvent* f = out.gait->fall()) out.failure += "; " + describeFailure(*f);
  }
  return out;
}

}  // namespace mrknee::biomech
