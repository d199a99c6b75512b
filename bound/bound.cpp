#include "bound/bound.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "base/errors.h"
#include "base/units.h"
#include "bound/plant.h"
#include "bound/shooting.h"

namespace mrknee::bound {

namespace {
std::string fmtCost(double v) {
  std::ostringstream o;
  o.precision(5);
  o << v;
  return o.str();
}

void requireBoundable(const biomech::Scenario& s) {
  if (s.mode != biomech::Mode::Bench)
    throw InputError("key mode: the bound is computed on the bench (mode bench); found " + biomech::modeName(s.mode));
  if (s.controller.actuator == biomech::Actuator::IdealDamper)
    throw InputError("key controller.actuator: the bound's plant is the MR damper or the ideal torque, not ideal-damper");
  if (s.damper.model == actuators::DamperModel::BoucWen && s.controller.actuator != biomech::Actuator::IdealTorque)
    throw InputError("key damper.model: the bound takes the sigmoid and Bingham laws (bouc-wen's internal states "
                     "are not in its plant)");
  if (s.bound.periodic && s.sim.eval_cycles >= s.sim.cycles)
    throw InputError("key bound.periodic: the orbit needs a cycle before the evaluated ones to be reached from the "
                     "initial state (sim.cycles " + std::to_string(s.sim.cycles) + ", sim.eval_cycles " +
                     std::to_string(s.sim.eval_cycles) + "): add a cycle or set bound.periodic false");
  const double n = s.sim.cycles * s.gait.cycle_s * s.controller.rate_hz;
  if (n > 2e5)
    throw InputError("key controller.rate_hz: the bound optimises one command per sample, and " +
                     std::to_string(static_cast<long long>(n)) + " samples are too many (at most 200000)");
}
}  // namespace

bool atLimit(double c, double lower, double upper) {
  if (lower <= -1e19 || upper >= 1e19) return false;  // IPOPT's "no bound": nothing to be at
  const double tol = kAtLimitFraction * (upper - lower);
  return c <= lower + tol || c >= upper - tol;
}

void markSaturatedSamples(const biomech::Scenario& s, biomech::RunResult& replay, double lower, double upper) {
  const bool torque = s.controller.actuator == biomech::Actuator::IdealTorque;
  for (biomech::SampleRow& row : replay.rows)
    row.saturated = atLimit(torque ? row.desired_torque_nm : row.current_cmd_a, lower, upper);
  if (replay.complete) replay.metrics.saturated_fraction = biomech::computeMetrics(s, replay.rows).saturated_fraction;
}

const std::vector<std::string>& shippedControllers() {
  static const std::vector<std::string> v{"sosmc", "smc", "pd", "pd-ct", "fsm", "constant"};
  return v;
}

std::vector<double> sampleWeights(const biomech::Scenario& s, const std::vector<double>& pct) {
  // computeMetrics' window: t in [eval_start, eval_end), half a sample of slack.
  const double dt = 1.0 / s.controller.rate_hz, slack = 0.5 * dt;
  const biomech::EvaluationWindow window = biomech::evaluationWindow(s);
  const double end = window.end_s, start = window.start_s;
  std::vector<double> w(pct.size(), 0.0);
  for (size_t k = 0; k < pct.size(); ++k) {
    const double t = k * dt;
    if (t < start - slack || t >= end - slack) continue;
    w[k] = dt * (pct[k] >= s.gait.toe_off_pct ? 1.0 : s.bound.stance_weight);
  }
  return w;
}

std::vector<double> scheduleOfRun(const biomech::Scenario& s, const biomech::RunResult& r) {
  std::vector<double> c;
  c.reserve(r.rows.size());
  const bool torque = s.controller.actuator == biomech::Actuator::IdealTorque;
  for (const biomech::SampleRow& row : r.rows) {
    const double v = torque ? row.desired_torque_nm : row.current_cmd_a;
    c.push_back(std::isnan(v) ? 0.0 : v);
  }
  return c;
}

double costOfRun(const biomech::Scenario& s, const biomech::RunResult& r) {
  std::vector<double> pct;
  for (const biomech::SampleRow& row : r.rows) pct.push_back(row.gait_percent);
  const std::vector<double> w = sampleWeights(s, pct);
  const std::vector<double> c = scheduleOfRun(s, r);
  double j = 0;
  for (size_t k = 0; k < r.rows.size(); ++k) {
    j += w[k] * r.rows[k].error_deg * r.rows[k].error_deg;
    if (k + 1 < c.size()) j += s.bound.current_change_weight * (c[k + 1] - c[k]) * (c[k + 1] - c[k]);
  }
  return j;
}

GradientCheck checkGradient(const ShootingProblem& p, const std::vector<double>& v, int count, unsigned seed,
                            double step) {
  GradientCheck g;
  ShootingProblem::Evaluation at, plus, minus;
  p.evaluate(v.data(), at);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, p.variables() - 1);
  double scale = 0;
  for (double x : at.gradient) scale = std::max(scale, std::abs(x));
  std::vector<double> w = v;
  for (int n = 0; n < count; ++n) {
    const int i = pick(rng);
    const double h = step * std::max(1.0, std::abs(v[i]));
    w[i] = v[i] + h;
    p.evaluate(w.data(), plus);
    w[i] = v[i] - h;
    p.evaluate(w.data(), minus);
    w[i] = v[i];
    auto compare = [&](double exact, double fd, double floor) {
      const double err = std::abs(exact - fd);
      g.max_abs_error = std::max(g.max_abs_error, err);
      g.max_rel_error = std::max(g.max_rel_error, err / std::max({std::abs(exact), std::abs(fd), floor}));
    };
    // Relative to the gradient's scale too: at an optimum most components are near 0.
    compare(at.gradient[i], (plus.cost - minus.cost) / (2 * h), 1e-3 * scale + 1e-12);
    // The defect Jacobian's column i, from the sparse triplets.
    std::vector<double> column(p.constraints(), 0.0);
    for (int e = 0; e < p.jacobianNonzeros(); ++e)
      if (p.jacobianCols()[e] == i) column[p.jacobianRows()[e]] = at.jacobian[e];
    for (int r = 0; r < p.constraints(); ++r)
      compare(column[r], (plus.defects[r] - minus.defects[r]) / (2 * h), 1e-6);
    ++g.components;
  }
  return g;
}

BoundResult computeBound(const biomech::Scenario& s, const BoundProgress& progress,
                         const std::vector<std::vector<double>>& extra_starts) {
  const auto t0 = std::chrono::steady_clock::now();
  biomech::validate(s);
  requireBoundable(s);
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  BoundResult out;
  out.scenario = s;
  const bool torque = s.controller.actuator == biomech::Actuator::IdealTorque;
  SolveOptions opt;
  // IPOPT takes |bounds| >= 1e19 as none: an unconstrained torque has no barrier terms.
  const double torque_limit = s.bound.torque_limit_nm > 0 ? s.bound.torque_limit_nm : 1e19;
  opt.lower = torque ? -torque_limit : 0.0;
  opt.upper = torque ? torque_limit : s.damper.i_max_a;
  opt.max_iterations = s.bound.max_iterations;
  opt.tolerance = s.bound.tolerance;

  const Plant plant(s, s.bound.substeps);
  std::vector<double> pct(plant.samples());
  for (int k = 0; k < plant.samples(); ++k) pct[k] = plant.gaitPercent(k);
  std::vector<double> w = sampleWeights(s, pct);
  // The error enters in radians, the cost is in deg^2 s.
  for (double& x : w) x *= kDegPerRad * kDegPerRad;
  const int seg = std::max(1, static_cast<int>(std::lround(s.bound.segment_s * s.controller.rate_hz)));
  // The orbit starts with the evaluated cycles (computeMetrics' eval_start_s).
  const int orbit =
      s.bound.periodic ? static_cast<int>(std::lround(biomech::evaluationWindow(s).start_s * s.controller.rate_hz)) : -1;
  const ShootingProblem problem(plant, w, s.bound.current_change_weight, seg, orbit);
  out.segments = problem.segments();
  out.variables = problem.variables();
  out.constraints = problem.constraints();

  // Every shipped controller on the same scenario: the warm start, and the rows `compare` shows.
  std::vector<std::pair<std::string, std::vector<double>>> starts;
  const ControllerRun* best = nullptr;
  for (const std::string& type : shippedControllers()) {
    biomech::Scenario c = s;
    c.controller.type = type;
    ControllerRun r{type, {}, INFINITY};
    try {
      biomech::validate(c);
    } catch (const InputError& e) {  // e.g. a current law on the ideal torque actuator
      r.run.complete = false;
      r.run.failure = std::string("not applicable: ") + e.what();
      say("controller " + type + ": " + r.run.failure);
      out.controllers.push_back(std::move(r));
      continue;
    }
    r.run = biomech::run(c);
    if (r.run.complete && static_cast<int>(r.run.rows.size()) == plant.samples()) r.cost = costOfRun(s, r.run);
    say("controller " + type + ": cost " + fmtCost(r.cost) + " deg^2 s");
    out.controllers.push_back(std::move(r));
  }
  for (const ControllerRun& r : out.controllers)
    if (std::isfinite(r.cost) && (!best || r.cost < best->cost)) best = &r;
  if (best) starts.push_back({"best controller (" + best->type + ")", scheduleOfRun(s, best->run)});
  const int n = plant.samples();
  starts.push_back({torque ? "0 N m" : "0 A", std::vector<double>(n, 0.0)});
  // The ideal actuator's second start: the gravity torque of the shank held level, about 4 N m.
  starts.push_back({torque ? "4 N m" : "Imax / 2", std::vector<double>(n, torque ? 4.0 : 0.5 * opt.upper)});
  std::mt19937_64 rng(static_cast<unsigned long long>(s.bound.seed));
  for (int r = 0; static_cast<int>(starts.size()) < s.bound.starts; ++r) {
    // A random schedule held for 50 ms pieces: smooth enough to be a sensible start.
    std::uniform_real_distribution<double> u(torque ? -4.0 : 0.0, torque ? 4.0 : opt.upper);
    std::vector<double> c(n);
    const int piece = std::max(1, static_cast<int>(0.05 * s.controller.rate_hz));
    for (int k = 0; k < n; ++k) c[k] = k % piece == 0 ? u(rng) : c[k - 1];
    starts.push_back({"random " + std::to_string(r + 1), c});
  }
  starts.resize(std::min<size_t>(starts.size(), static_cast<size_t>(s.bound.starts)));
  for (size_t e = 0; e < extra_starts.size(); ++e) starts.push_back({"given " + std::to_string(e + 1), extra_starts[e]});

  double best_cost = INFINITY;
  bool best_feasible = false;
  for (auto& [name, c] : starts) {
    c.resize(n, c.empty() ? 0.0 : c.back());
    StartReport rep{name, problem.costOf(c), {}};
    rep.solve = solveWithIpopt(problem, c, opt);
    say("start " + name + ": cost " + fmtCost(rep.start_cost) + " -> " + fmtCost(rep.solve.cost) + " deg^2 s (" +
        std::to_string(rep.solve.iterations) + " iterations, " + rep.solve.status +
        (rep.solve.feasible ? "" : ", the orbit not closed: gap " + fmtCost(rep.solve.periodicity_gap)) + ")");
    // Feasible (the orbit closed) before cheaper.
    const bool better = out.controls.empty() || (rep.solve.feasible && !best_feasible) ||
                        (rep.solve.feasible == best_feasible && rep.solve.cost < best_cost);
    if (better) {
      best_cost = rep.solve.cost;
      best_feasible = rep.solve.feasible;
      out.controls = rep.solve.controls;
      out.best_start = name;
      // ipopt_solve.cpp's statusName: "solved" or "solved to acceptable level", also when IPOPT's point
      // ended a rounding above its start and the start was kept ("solved (ended above its start: ...)").
      out.converged = rep.solve.status.rfind("solved", 0) == 0;
    }
    rep.solve.controls.clear();
    out.starts.push_back(std::move(rep));
  }
  out.cost = best_cost;
  const State3 gap = problem.periodicityGap(out.controls);
  out.periodicity_gap_deg = kDegPerRad * std::abs(gap[0]);
  out.periodicity_gap_deg_s = kDegPerRad * std::abs(gap[1]);
  out.gradient = checkGradient(problem, problem.variablesOf(out.controls), 12, 7);

  // The replay: the schedule open-loop through the Simbody plant.
  const controllers::ScheduleLaw law(out.controls, plant.dt(), torque);
  out.replay = biomech::run(s, &law);
  out.replay.law_label = "passivity bound's schedule";
  out.replay_cost = out.replay.complete ? costOfRun(s, out.replay) : INFINITY;
  markSaturatedSamples(s, out.replay, opt.lower, opt.upper);
  const std::vector<State3> x = problem.rollout(out.controls);
  out.optimiser_knee_deg.resize(n);
  for (int k = 0; k < n; ++k) {
    out.optimiser_knee_deg[k] = kDegPerRad * plant.kneeRad(x[k], k);
    if (k < static_cast<int>(out.replay.rows.size()))
      out.replay_max_deviation_deg =
          std::max(out.replay_max_deviation_deg, std::abs(out.replay.rows[k].knee_deg - out.optimiser_knee_deg[k]));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace mrknee::bound
