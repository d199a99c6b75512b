#include "bound/ipopt_solve.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace mrknee::bound {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class ShootingTnlp : public Ipopt::TNLP {
 public:
  ShootingTnlp(const ShootingProblem& p, std::vector<double> start, const SolveOptions& o)
      : p_(p), start_(std::move(start)), o_(o) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.variables();
    m = p_.constraints();
    nnz_jac = p_.jacobianNonzeros();
    nnz_h = 0;  // limited-memory Hessian
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      const bool control = i < p_.controls();
      xl[i] = control ? o_.lower : -1e19;  // IPOPT's infinity is 1e19 by default
      xu[i] = control ? o_.upper : 1e19;
    }
    for (Index i = 0; i < m; ++i) gl[i] = gu[i] = 0.0;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
    return true;
  }
  bool eval_f(Index, const Number* x, bool new_x, Number& f) override {
    refresh(x, new_x);
    f = ev_.cost;
    return std::isfinite(f);
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
    refresh(x, new_x);
    std::copy(ev_.gradient.begin(), ev_.gradient.begin() + n, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool new_x, Index m, Number* g) override {
    refresh(x, new_x);
    std::copy(ev_.defects.begin(), ev_.defects.begin() + m, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      for (Index i = 0; i < nele; ++i) rows[i] = p_.jacobianRows()[i], cols[i] = p_.jacobianCols()[i];
      return true;
    }
    refresh(x, new_x);
    std::copy(ev_.jacobian.begin(), ev_.jacobian.begin() + nele, values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index m,
                         const Number* g, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution_.assign(x, x + n);
    nlp_cost_ = obj;
    violation_ = 0;
    for (Index i = 0; i < m; ++i) violation_ = std::max(violation_, std::abs(g[i]));
  }

  std::vector<double> solution_;
  double nlp_cost_ = NAN, violation_ = NAN;

 private:
  void refresh(const Number* x, bool new_x) {
    if (!new_x && have_) return;
    p_.evaluate(x, ev_);
    have_ = true;
  }
  const ShootingProblem& p_;
  std::vector<double> start_;
  SolveOptions o_;
  ShootingProblem::Evaluation ev_;
  bool have_ = false;
};

std::string statusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "solved";
    case Ipopt::Solved_To_Acceptable_Level: return "solved to acceptable level";
    case Ipopt::Maximum_Iterations_Exceeded: return "iteration limit";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction too small";
    case Ipopt::Restoration_Failed: return "restoration failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "time limit";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible";
    default: return "ipopt status " + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

SolveReport solveWithIpopt(const ShootingProblem& problem, const std::vector<double>& start_controls,
                           const SolveOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> start = start_controls;
  for (double& c : start) c = std::clamp(c, o.lower, o.upper);
  Ipopt::SmartPtr<ShootingTnlp> nlp = new ShootingTnlp(problem, problem.variablesOf(start), o);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  app->Options()->SetNumericValue("tol", o.tolerance);
  // Stop when progress stalls at 100 x the tolerance rather than spending the iteration limit.
  app->Options()->SetNumericValue("acceptable_tol", 100 * o.tolerance);
  app->Options()->SetIntegerValue("acceptable_iter", 10);
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // A longer quasi-Newton memory than IPOPT's 6 pairs: the schedule's thousands of
  // variables are coupled along the whole cycle (fewer iterations measured at 30).
  app->Options()->SetIntegerValue("limited_memory_max_history", 30);
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("IPOPT failed to initialise");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  SolveReport r;
  r.status = statusName(status);
  r.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  const std::vector<double> sol = nlp->solution_.empty() ? problem.variablesOf(start) : nlp->solution_;
  r.controls.assign(sol.begin(), sol.begin() + problem.controls());
  for (double& c : r.controls) c = std::clamp(c, o.lower, o.upper);
  r.cost = problem.costOf(r.controls);
  // An interior-point iterate can end worse than its start (an iteration limit,
  // a failed restoration); the bound keeps the better of the two.
  const double start_cost = problem.costOf(start);
  if (!(r.cost <= start_cost)) {
    r.controls = start;
    r.cost = start_cost;
    r.status += " (ended above its start: the start kept)";
  }
  r.nlp_cost = nlp->nlp_cost_;
  r.constraint_violation = nlp->violation_;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace mrknee::bound
