#include "biomech/run.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "biomech/errors.h"
#include "biomech/knee_model.h"

namespace mrknee::biomech {

using namespace SimTK;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Turns each controller sample into a row, and watches the stroke.
class Recorder : public controllers::SampleObserver {
 public:
  Recorder(const Scenario& s, RunResult& out) : scenario_(s), out_(out), stations_(geometry::stationsOf(s.linkage)) {}
  void attach(const KneeModel* model) { model_ = model; }

  bool onSample(const State& s, const controllers::Measurement&, const controllers::ControlOutput& c) override {
    const double t = s.getTime();
    const double thigh = model_->thighAngle(s), knee = model_->kneeFlexion(s);
    const double knee_ref = model_->reference().at(t).knee;
    const actuators::DamperReading d = model_->damper().read(s);
    const double arm = geometry::damperKinematics(stations_, knee).moment_arm_m;
    SampleRow r{t,
                model_->reference().gaitPercent(t),
                thigh * kDeg,
                (thigh - knee) * kDeg,
                knee * kDeg,
                knee_ref * kDeg,
                (knee - knee_ref) * kDeg,
                c.current_cmd_a,
                d.current_a,
                d.length_m * 1e3,
                d.velocity_m_s * 1e3,
                d.force_n,
                d.force_n * arm + model_->kneeTorque().heldTorque(s),
                c.desired_torque_nm,
                c.sliding_surface,
                c.saturated};
    out_.rows.push_back(r);
    if (!std::isfinite(knee) || !std::isfinite(model_->kneeFlexionRate(s)) || !std::isfinite(d.current_a)) {
      fail(t, "the state is not finite (knee " + std::to_string(knee * kDeg) + " deg)");
      return false;
    }
    return watchStroke(t, r.gait_percent, d.length_m);
  }

 private:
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

std::unique_ptr<Integrator> makeIntegrator(const std::string& name, const MultibodySystem& sys) {
  if (name == "rk3") return std::make_unique<RungeKutta3Integrator>(sys);
  if (name == "rk-feldberg") return std::make_unique<RungeKuttaFeldbergIntegrator>(sys);
  if (name == "verlet") return std::make_unique<VerletIntegrator>(sys);
  if (name == "cpodes") return std::make_unique<CPodesIntegrator>(sys);
  return std::make_unique<RungeKuttaMersonIntegrator>(sys);
}

}  // namespace

RunResult run(const Scenario& scenario) {
  validate(scenario);
  RunResult out;
  const double duration = scenario.sim.cycles * scenario.gait.cycle_s;
  out.rows.reserve(static_cast<size_t>(duration * scenario.controller.rate_hz) + 2);
  Recorder recorder(scenario, out);
  KneeModel model(scenario, &recorder);
  recorder.attach(&model);
  if (model.bpnn()) out.bpnn = model.bpnn()->report();

  const auto t0 = std::chrono::steady_clock::now();
  // The PeriodicEventHandler takes its first sample, at t = 0, when the stepper
  // is initialised; the run ends at `duration`, before the sample there.
  State state = model.initialState();
  auto integ = makeIntegrator(scenario.sim.integrator, model.system());
  integ->setAccuracy(scenario.sim.accuracy);
  integ->setMaximumStepSize(1.0 / scenario.controller.rate_hz);
  TimeStepper stepper(model.system(), *integ);
  stepper.initialize(state);
  try {
    if (out.complete) stepper.stepTo(duration);
  } catch (const std::exception& e) {
    // Simbody throws when the integrator fails (step size underflow, NaN).
    out.complete = false;
    std::ostringstream o;
    o << "at t = " << stepper.getState().getTime() << " s: the integrator failed: " << e.what();
    out.failure = o.str();
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.simulated_s = stepper.getState().getTime();
  out.integrator_steps = integ->getNumStepsTaken();
  out.realizations = integ->getNumRealizations();
  out.step_failures = integ->getNumErrorTestFailures();
  if (out.complete && !out.rows.empty()) out.metrics = computeMetrics(scenario, out.rows);
  return out;
}

}  // namespace mrknee::biomech
