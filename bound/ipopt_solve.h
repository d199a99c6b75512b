// Solves a ShootingProblem with IPOPT (COIN-OR, Debian's coinor-libipopt-dev):
// an interior-point method for the bounds on the commands and the defect
// equalities, with exact first derivatives and a limited-memory quasi-Newton
// Hessian (the exact Hessian would need second-order sensitivities).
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

struct SolveReport {
  std::vector<double> controls;  // the best point's commands
  double cost = 0;               // its cost along its own rollout (defects closed)
  double nlp_cost = 0;           // the NLP's objective at the solution
  double constraint_violation = 0;  // largest |defect|
  int iterations = 0;
  std::string status;            // IPOPT's return status, in words
  double seconds = 0;
};

SolveReport solveWithIpopt(const ShootingProblem& problem, const std::vector<double>& start_controls,
                           const SolveOptions& options);

}  // namespace mrknee::bound
