// Solves a ShootingProblem with IPOPT (COIN-OR, Debian's coinor-libipopt-dev):
// an interior-point method for the bounds on the commands and the defect
// equalities, with exact first derivatives and a limited-memory quasi-Newton
// Hessian (the exact Hessian would need second-order sensitivities). Solves are
// serialised within a process (the sequential MUMPS under IPOPT is not thread-safe).
#pragma once

#include <string>
#include <vector>

#include "bound/shooting.h"

namespace mrknee::bound {

struct SolveOptions {
  double lower = 0, upper = 2;  // bounds on every command
  int max_iterations = 300;
  double tolerance = 1e-8;      // IPOPT's tol, on the scaled NLP error
  int print_level = 0;
};

// A rollout closes its periodic orbit within this (rad, rad/s, A): IPOPT's own
// constraint tolerance is 1e-4 on the defects; the rollout adds up their residue.
constexpr double kFeasibleGap = 1e-3;

struct SolveReport {
  std::vector<double> controls;  // the best point's commands
  double cost = 0;               // its cost along its own rollout (defects closed)
  double nlp_cost = 0;           // the NLP's objective at the solution
  double constraint_violation = 0;  // largest |defect|
  double periodicity_gap = 0;       // largest |x_N - x_orbit| of the controls' rollout (0 when not periodic)
  bool feasible = true;             // periodicity_gap within kFeasibleGap
  int iterations = 0;
  std::string status;            // IPOPT's return status, in words
  double seconds = 0;
};

SolveReport solveWithIpopt(const ShootingProblem& problem, const std::vector<double>& start_controls,
                           const SolveOptions& options);

}  // namespace mrknee::bound
