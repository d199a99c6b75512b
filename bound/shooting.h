// The bound as a nonlinear program by multiple shooting: the horizon's N held
// commands are split into segments; each segment starts from a state of its own
// (a variable, except the first, which is the plant's initial state), and
// continuity between segments is an equality constraint (the defect). One
// segment over the whole horizon is single shooting.
//
// Variables v = [c_0 .. c_{N-1}, s_1, .., s_{S-1}] (s_j: the 3-state at the start
// of segment j). Cost J = sum_k w_k e_k^2 + rho sum_k (c_{k+1} - c_k)^2, with e_k
// the knee error at sample k (rad) and w_k the sample's weight (s).
// Gradients are exact for the discrete model: each sample's Jacobian comes from
// automatic differentiation (Plant::step), the cost gradient from the adjoint
// recursion lambda_k = de^2/dx_k + A_k^T lambda_{k+1}, dJ/dc_k = b_k^T lambda_{k+1},
// and the defects' Jacobian from the products A_{n-1} .. A_{k+1} b_k, formed backward.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "bound/plant.h"

namespace mrknee::bound {

class ShootingProblem {
 public:
  // weights: per sample (size N). segment_samples >= 1 (>= N: single shooting).
  ShootingProblem(const Plant& plant, std::vector<double> weights, double change_weight, int segment_samples);

  int controls() const { return plant_.samples(); }
  int segments() const { return static_cast<int>(starts_.size()); }
  int variables() const { return controls() + 3 * (segments() - 1); }
  int constraints() const { return 3 * (segments() - 1); }
  int jacobianNonzeros() const { return static_cast<int>(jac_rows_.size()); }
  const std::vector<int>& jacobianRows() const { return jac_rows_; }
  const std::vector<int>& jacobianCols() const { return jac_cols_; }

  struct Evaluation {
    double cost = 0;
    std::vector<double> gradient;  // size variables()
    std::vector<double> defects;   // size constraints()
    std::vector<double> jacobian;  // values in jacobianRows/Cols order
  };
  // Everything at v at once (the solver asks for the parts separately; cache it).
  void evaluate(const double* v, Evaluation& out) const;

  // The variables of a schedule: its controls, and the segment states its rollout passes through.
  std::vector<double> variablesOf(const std::vector<double>& controls) const;
  // The single-shooting rollout: x_0 .. x_{N-1} under these controls.
  std::vector<State3> rollout(const std::vector<double>& controls) const;
  // The cost of a schedule along its own rollout (no defects).
  double costOf(const std::vector<double>& controls) const;
  double kneeError(const State3& x, int k) const { return plant_.kneeRad(x, k) - plant_.kneeRefRad(k); }
  const Plant& plant() const { return plant_; }

 private:
  const Plant& plant_;
  std::vector<double> w_;
  double rho_;
  std::vector<int> starts_;  // first sample of each segment; segment j is [starts_[j], starts_[j+1])
  std::vector<int> jac_rows_, jac_cols_;
  int segmentEnd(int j) const { return j + 1 < segments() ? starts_[j + 1] : controls(); }
};

}  // namespace mrknee::bound
