#include "biomech/run.h"

#include <chrono>
#include <sstream>

#include "biomech/fixed_step.h"
#include "biomech/knee_model.h"
#include "biomech/run_guards.h"
#include "biomech/sample_rows.h"
#include "biomech/swing_foot_watch.h"
#include "controllers/external_law.h"

namespace mrknee::biomech {

using namespace SimTK;

namespace {

// Each controller sample: its rows (sample_rows.h), the swing replays' foot metrics
// (swing_foot_watch.h), and what ends a run early (run_guards.h), whose message
// it prefixes with the time.
class Recorder : public controllers::SampleObserver {
 public:
  Recorder(const Scenario& s, RunResult& out)
      : scenario_(s), out_(out), stations_(geometry::stationsOf(s.linkage)), swing_foot_(s), stroke_(s) {}
  void attach(const KneeModel* model) { model_ = model; }

  bool onSample(const State& s, const controllers::Measurement& m, const controllers::ControlOutput& c) override {
    const double t = s.getTime();
    const actuators::DamperReading d = model_->damper().read(s);
    const SampleRow r = sampleRow(*model_, stations_, s, d, c);
    out_.rows.push_back(r);
    if (model_->ledger()) {
      out_.walk_rows.push_back(walkRow(*model_, s, m));
      if (const std::string fall = fallOf(out_.walk_rows.back(), scenario_.walk.fall_drop_m); !fall.empty()) {
        fell_at_ = t;
        return fail(t, fall);
      }
    } else if (model_->foot()) {
      swing_foot_.onSample(*model_, s, t, r.gait_percent);
    }
    if (const std::string why = nonFiniteState(*model_, s, d.current_a); !why.empty()) return fail(t, why);
    if (const std::string why = stroke_.onSample(t, r.gait_percent, d.length_m, out_.stroke_events); !why.empty())
      return fail(t, why);
    return true;
  }

  const std::optional<WalkMetrics>& swingFootMetrics() const { return swing_foot_.metrics(); }
  std::optional<double> fellAt() const { return fell_at_; }  // the time of the fall that ended the run

 private:
  bool fail(double t, const std::string& what) {
    std::ostringstream o;
    o << "at t = " << t << " s (" << model_->reference().gaitPercent(t) << " % of the cycle): " << what;
    out_.complete = false;
    out_.failure = o.str();
    return false;
  }

  const Scenario& scenario_;
  RunResult& out_;
  geometry::Stations stations_;
  const KneeModel* model_ = nullptr;
  SwingFootWatch swing_foot_;
  StrokeWatch stroke_;
  std::optional<double> fell_at_;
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
  if (scenario.mode == Mode::Swing) out.walk = recorder.swingFootMetrics().value_or(WalkMetrics{});
  if (out.complete && !out.rows.empty()) out.metrics = computeMetrics(scenario, out.rows);
  if (scenario.mode == Mode::Walk && !out.rows.empty()) {
    out.gait = computeWalkSummary(scenario, out.rows, out.walk_rows, recorder.fellAt());
    // The fall's message names its knee cause (walk_failures.h).
    if (const FailureEvent* f = out.gait->fall()) out.failure += "; " + describeFailure(*f);
  }
  return out;
}

}  // namespace mrknee::biomech
