#include "biomech/fixed_step.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "biomech/knee_model.h"

namespace mrknee::biomech {

using namespace SimTK;

std::optional<FixedScheme> fixedSchemeOf(IntegratorKind integrator) {
  switch (integrator) {
    case IntegratorKind::FixedEuler: return FixedScheme::SemiEuler;
    case IntegratorKind::FixedRk2: return FixedScheme::Rk2;
    case IntegratorKind::FixedRk3: return FixedScheme::Rk3;
    case IntegratorKind::FixedRk4: return FixedScheme::Rk4;
    default: return std::nullopt;
  }
}

namespace {

// An explicit Runge-Kutta method's Butcher tableau (lower-triangular a).
struct Tableau {
  int stages;
  double a[4][4], b[4], c[4];
};
constexpr Tableau kHeun{2, {{0}, {1}}, {0.5, 0.5}, {0, 1}};
constexpr Tableau kKutta3{3, {{0}, {0.5}, {-1, 2}}, {1 / 6.0, 4 / 6.0, 1 / 6.0}, {0, 0.5, 1}};
constexpr Tableau kClassic4{4, {{0}, {0.5}, {0, 0.5}, {0, 0, 1}}, {1 / 6.0, 1 / 3.0, 1 / 3.0, 1 / 6.0}, {0, 0.5, 0.5, 1}};

class Stepper {
 public:
  Stepper(const KneeModel& m, FixedScheme scheme, FixedStepStats& stats)
      : sys_(m.system()), matter_(m.matter()), scheme_(scheme), stats_(stats) {}

  // The state at its time made consistent with the prescribed hip and realized
  // to Velocity: what a sample reads. A state already there is left alone, so a
  // sample and the step after it share the Position and Velocity stages (the
  // command invalidates only Dynamics).
  void prepare(State& s) const {
    if (s.getSystemStage() >= Stage::Velocity) return;
    sys_.realize(s, Stage::Time);
    sys_.prescribeQ(s);
    sys_.realize(s, Stage::Position);
    sys_.prescribeU(s);
    sys_.realize(s, Stage::Velocity);
  }

  // One step from s's time to t1.
  void step(State& s, double t1) {
    const double h = t1 - s.getTime();
    switch (scheme_) {
      case FixedScheme::SemiEuler: semiEuler(s, h); break;
      case FixedScheme::Rk2: rk(s, kHeun, h); break;
      case FixedScheme::Rk3: rk(s, kKutta3, h); break;
      case FixedScheme::Rk4: rk(s, kClassic4, h); break;
    }
    s.setTime(t1);  // exactly: the last sub-step lands on the sample
    ++stats_.steps;
    const Vector& y = s.getY();
    const double* yp = y.getContiguousScalarData();
    for (int i = 0; i < y.size(); ++i)
      if (!std::isfinite(yp[i])) throw std::runtime_error("the state is not finite");
  }

 private:
  void evaluate(State& s) {
    prepare(s);
    sys_.realize(s, Stage::Acceleration);
    ++stats_.realizations;
  }

  // u and z with the rates at the start, then q with the new u (q' = N(q) u).
  void semiEuler(State& s, double h) {
    evaluate(s);
    u_ = s.getU() + h * s.getUDot();
    z_ = s.getZ() + h * s.getZDot();
    matter_.multiplyByN(s, false, u_, qdot_);
    q_ = s.getQ() + h * qdot_;
    s.updQ() = q_;
    s.updU() = u_;
    s.updZ() = z_;
  }

  // In place on raw arrays: SimTK's Vector expressions allocate a temporary per
  // term, and its element access and assignment are out-of-line calls (a
  // measurable share of a step this small). The state's Y is contiguous.
  void rk(State& s, const Tableau& tb, double h) {
    const double t0 = s.getTime();
    const int n = s.getNY();
    const double* y_start = s.getY().getContiguousScalarData();
    y0_.assign(y_start, y_start + n);
    for (int i = 0; i < tb.stages; ++i) {
      if (i > 0) {
        double* y = s.updY().updContiguousScalarData();
        for (int e = 0; e < n; ++e) {
          double v = y0_[e];
          for (int j = 0; j < i; ++j) v += h * tb.a[i][j] * k_[j][e];
          y[e] = v;
        }
        s.setTime(t0 + tb.c[i] * h);
      }
      evaluate(s);
      const double* yd = s.getYDot().getContiguousScalarData();
      k_[i].assign(yd, yd + n);
    }
    double* y = s.updY().updContiguousScalarData();
    for (int e = 0; e < n; ++e) {
      double v = y0_[e];
      for (int i = 0; i < tb.stages; ++i) v += h * tb.b[i] * k_[i][e];
      y[e] = v;
    }
  }

  const MultibodySystem& sys_;
  const SimbodyMatterSubsystem& matter_;
  FixedScheme scheme_;
  FixedStepStats& stats_;
  Vector u_, z_, q_, qdot_;  // kept to spare an allocation a step
  std::vector<double> y0_, k_[4];
};

}  // namespace

bool integrateFixed(const KneeModel& model, FixedScheme scheme, double max_step_s, double t_end, State& s,
                    FixedStepStats& stats) {
  const controllers::SampledController& controller = model.controller();
  const double period = controller.getEventInterval();
  Stepper stepper(model, scheme, stats);
  // The sample times as PeriodicEventHandler::getNextEventTime computes them
  // (count * period, the first at or after the start), so both paths sample at
  // bit-identical times.
  double t = s.getTime();
  long count = static_cast<long>(std::floor(t / period));
  double next = count * period;
  while (next < t) next = ++count * period;
  // Walking's other scheduled event: the sound leg's heel strikes.
  const ScheduledEventHandler* leg = model.rigEvents();
  double next_leg = leg ? leg->getNextEventTime(s, true) : INFINITY;
  for (;;) {
    if (t >= t_end) break;  // an interval ends before the events at its end
    if (t == next) {
      stepper.prepare(s);
      if (!controller.sample(s)) return false;
      next = ++count * period;
    }
    if (t == next_leg) {
      stepper.prepare(s);  // the foot goes under the body's position
      bool terminate = false;
      leg->handleEvent(s, 0.0, terminate);
      next_leg = leg->getNextEventTime(s, false);
    }
    const double target = std::min({next, next_leg, t_end}), span = target - t;
    const int n = std::max(1, static_cast<int>(std::ceil(span / max_step_s - 1e-9)));
    for (int j = 1; j <= n; ++j) stepper.step(s, j == n ? target : t + span * j / n);
    t = target;
  }
  stepper.prepare(s);
  return true;
}

}  // namespace mrknee::biomech
