// The fast path for sampled control: a mrknee-owned fixed-step loop whose steps
// land on every controller sample. Between samples the command is held, so the
// dynamics are smooth there and an error-controlled method gains nothing from
// its error estimate but pays its stages (RK-Merson: 5 realizations per 1 ms
// step, every step capped by the sample). Here a sample interval is split into
// ceil(interval / sim.fixed_step_s) equal sub-steps of an explicit scheme, and
// each stage costs one realization. The coil current is in closed form
// (actuators::CoilModel::ClosedForm), so no stiff lag state limits the step.
#pragma once

#include <Simbody.h>

#include <optional>

#include "biomech/scenario.h"

namespace mrknee::biomech {

class KneeModel;

// semi-euler: semi-explicit (symplectic) Euler, u first and q with the new u
// (Hairer, Lubich, Wanner, Geometric Numerical Integration, 2006, sec. I.1.2;
// Simbody's SemiExplicitEulerIntegrator), first order, 1 realization a step.
// rk2: Heun, rk3: Kutta's third order, rk4: the classical fourth order
// (Hairer, Norsett, Wanner, Solving ODEs I, 1993, sec. II.1), 2, 3, 4 a step.
enum class FixedScheme { SemiEuler, Rk2, Rk3, Rk4 };

// The scheme of a sim.integrator (fixed-euler, fixed-rk2, fixed-rk3, fixed-rk4),
// or none for Simbody's integrators.
std::optional<FixedScheme> fixedSchemeOf(IntegratorKind integrator);

struct FixedStepStats {
  long long steps = 0, realizations = 0;
};

// Integrates s from its time to t_end with sub-steps of at most max_step_s, and
// takes the controller's samples where Simbody's PeriodicEventHandler under a
// TimeStepper would: at every multiple of the period from s's time (included)
// to t_end (excluded). Returns false when the controller's observer asked to
// stop (s is then the state of that sample). Throws std::runtime_error when the
// state stops being finite.
bool integrateFixed(const KneeModel& model, FixedScheme scheme, double max_step_s, double t_end, SimTK::State& s,
                    FixedStepStats& stats);

}  // namespace mrknee::biomech
