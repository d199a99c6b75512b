#include "bound/shooting.h"

#include <algorithm>
#include <stdexcept>

namespace mrknee::bound {

ShootingProblem::ShootingProblem(const Plant& plant, std::vector<double> weights, double change_weight,
                                 int segment_samples)
    : plant_(plant), w_(std::move(weights)), rho_(change_weight) {
  if (static_cast<int>(w_.size()) != plant.samples()) throw std::invalid_argument("one weight per sample expected");
  const int n = plant.samples(), len = std::max(1, segment_samples);
  for (int k = 0; k < n; k += len) starts_.push_back(k);
  // Defect j (rows 3j..3j+2) = end state of segment j minus s_{j+1}.
  for (int j = 0; j + 1 < segments(); ++j) {
    for (int r = 0; r < 3; ++r) {
      if (j > 0)
        for (int col = 0; col < 3; ++col) jac_rows_.push_back(3 * j + r), jac_cols_.push_back(n + 3 * (j - 1) + col);
      for (int k = starts_[j]; k < segmentEnd(j); ++k) jac_rows_.push_back(3 * j + r), jac_cols_.push_back(k);
      jac_rows_.push_back(3 * j + r), jac_cols_.push_back(n + 3 * j + r);
    }
  }
}

void ShootingProblem::evaluate(const double* v, Evaluation& out) const {
  const int n = controls();
  out.cost = 0;
  out.gradient.assign(variables(), 0.0);
  out.defects.assign(constraints(), 0.0);
  out.jacobian.assign(jacobianNonzeros(), 0.0);
  // The current-change regularisation.
  for (int k = 0; k + 1 < n; ++k) {
    const double d = v[k + 1] - v[k];
    out.cost += rho_ * d * d;
    out.gradient[k] -= 2 * rho_ * d;
    out.gradient[k + 1] += 2 * rho_ * d;
  }
  std::vector<Eigen::Matrix3d> A;
  std::vector<Eigen::Vector3d> b;
  std::vector<State3> x;
  size_t jac_at = 0;
  for (int j = 0; j < segments(); ++j) {
    const int k0 = starts_[j], k1 = segmentEnd(j), len = k1 - k0;
    A.resize(len), b.resize(len), x.resize(len + 1);
    x[0] = j == 0 ? plant_.initialState() : State3(v[n + 3 * (j - 1)], v[n + 3 * (j - 1) + 1], v[n + 3 * (j - 1) + 2]);
    for (int i = 0; i < len; ++i) x[i + 1] = plant_.step(x[i], v[k0 + i], k0 + i, A[i], b[i]);
    // Cost and its adjoint; de/dx = (-1, 0, 0) (knee = thigh - th2).
    Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
    for (int i = len - 1; i >= 0; --i) {
      out.gradient[k0 + i] += b[i].dot(lambda);
      const double e = kneeError(x[i], k0 + i), w = w_[k0 + i];
      out.cost += w * e * e;
      lambda = A[i].transpose() * lambda;
      lambda[0] += -2.0 * w * e;
    }
    if (j > 0)
      for (int r = 0; r < 3; ++r) out.gradient[n + 3 * (j - 1) + r] += lambda[r];
    if (j + 1 == segments()) break;
    // The defect and its Jacobian, in the order the constructor laid it out.
    const State3 next(v[n + 3 * j], v[n + 3 * j + 1], v[n + 3 * j + 2]);
    const State3 defect = x[len] - next;
    Eigen::Matrix<double, 3, Eigen::Dynamic> dc(3, len);
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    for (int i = len - 1; i >= 0; --i) {
      dc.col(i) = P * b[i];
      P = P * A[i];
    }
    for (int r = 0; r < 3; ++r) {
      out.defects[3 * j + r] = defect[r];
      if (j > 0)
        for (int col = 0; col < 3; ++col) out.jacobian[jac_at++] = P(r, col);
      for (int i = 0; i < len; ++i) out.jacobian[jac_at++] = dc(r, i);
      out.jacobian[jac_at++] = -1.0;
    }
  }
}

std::vector<State3> ShootingProblem::rollout(const std::vector<double>& c) const {
  std::vector<State3> x(controls());
  x[0] = plant_.initialState();
  for (int k = 0; k + 1 < controls(); ++k) x[k + 1] = plant_.step(x[k], c[k], k);
  return x;
}

std::vector<double> ShootingProblem::variablesOf(const std::vector<double>& c) const {
  std::vector<double> v(c.begin(), c.end());
  v.resize(variables());
  State3 x = plant_.initialState();
  int k = 0;
  for (int j = 1; j < segments(); ++j) {
    for (; k < starts_[j]; ++k) x = plant_.step(x, c[k], k);
    for (int r = 0; r < 3; ++r) v[controls() + 3 * (j - 1) + r] = x[r];
  }
  return v;
}

double ShootingProblem::costOf(const std::vector<double>& c) const {
  const std::vector<State3> x = rollout(c);
  double j = 0;
  for (int k = 0; k < controls(); ++k) {
    const double e = kneeError(x[k], k);
    j += w_[k] * e * e;
    if (k + 1 < controls()) j += rho_ * (c[k + 1] - c[k]) * (c[k + 1] - c[k]);
  }
  return j;
}

}  // namespace mrknee::bound
