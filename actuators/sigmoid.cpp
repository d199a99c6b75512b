#include "actuators/sigmoid.h"
#include "actuators/law_templates.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "actuators/least_squares.h"

namespace mrknee::actuators {

const std::array<Table4Row, 6>& seedTable4() {
  // Zuo et al. 2021, Table 4 (parameter identification of the adjustable sigmoid model).
  static const std::array<Table4Row, 6> rows{{
      {0.0, 1.63, 0.30, -0.42, 0.32, -0.13},
      {0.4, 26.75, 0.31, -0.47, 0.36, -0.89},
      {0.8, 50.48, 0.39, -0.45, 0.35, -1.23},
      {1.2, 80.56, 0.31, -0.50, 0.31, -3.13},
      {1.6, 100.09, 0.37, -0.43, 0.34, -4.24},
      {2.0, 115.96, 0.25, -0.55, 0.31, -5.94},
  }};
  return rows;
}

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fitLine: need two or more (x, y) pairs");
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double den = n * sxx - sx * sx;
  if (den == 0.0) throw std::invalid_argument("fitLine: all x are equal");
  LineFit f;
  f.slope = (n * sxy - sx * sy) / den;
  f.intercept = (sy - f.slope * sx) / n;
  return f;
}

namespace {
Eigen::Vector3d fitSaturatingFm(const SigmoidParams& line);
}

SigmoidParams seedSigmoidParams() {
  std::vector<double> i, fm, f0;
  for (const auto& r : seedTable4()) {
    i.push_back(r.current_a);
    fm.push_back(r.fm_n);
    f0.push_back(r.f0_n);
  }
  const LineFit lfm = fitLine(i, fm), lf0 = fitLine(i, f0);
  SigmoidParams p;
  p.b1_n_per_a = lfm.slope;
  p.c1_n = lfm.intercept;
  p.b2_n_per_a = lf0.slope;
  p.c2_n = lf0.intercept;
  static const Eigen::Vector3d sat = fitSaturatingFm(p);  // every default damper has it: fitted once
  p.sat_b1_n_per_a = sat[0], p.sat_c1_n = sat[1], p.i_sat_a = sat[2];
  return p;
}

namespace {
// b1s, c1s, Is: Fm = c1s + b1s Is tanh(I / Is) through Table 4's Fm.
Eigen::Vector3d fitSaturatingFm(const SigmoidParams& line) {
  const auto& rows = seedTable4();
  auto residuals = [&rows](const Eigen::VectorXd& q, Eigen::VectorXd& r) {
    SigmoidParams t;
    t.fm_dependence = CurrentDependence::Saturating;
    t.sat_b1_n_per_a = q[0], t.sat_c1_n = q[1], t.i_sat_a = q[2];
    for (size_t i = 0; i < rows.size(); ++i) r[i] = sigmoidFm(t, rows[i].current_a) - rows[i].fm_n;
  };
  // From the line's slope and intercept and a saturation current of the order of Table 4's range.
  return leastSquares(residuals, Eigen::Vector3d(line.b1_n_per_a, line.c1_n, 2.0), rows.size()).params;
}
}  // namespace

SigmoidParams seedSaturatingSigmoidParams() {
  SigmoidParams p = seedSigmoidParams();
  p.fm_dependence = CurrentDependence::Saturating;
  return p;
}

double sigmoidFm(const SigmoidParams& p, double current_a) { return sigmoidFmT(p, current_a); }

namespace {
double law(double fm, double a, double k, double c0, double f0, double x, double v) {
  const double u = v + k * x;
  // (1 - e^{-au}) / (1 + e^{-au}) = tanh(au/2), without overflow for large |u|.
  return fm * std::tanh(0.5 * a * u) + c0 * u + f0;
}
}  // namespace

double sigmoidForce(const SigmoidParams& p, double current_a, double x_mm, double v_mm_s) {
  return sigmoidForceT(p, current_a, x_mm, v_mm_s);
}

double sigmoidForceRow(const Table4Row& r, double x_mm, double v_mm_s) {
  return law(r.fm_n, r.a_s_per_mm, r.k_per_s, r.c0_ns_per_mm, r.f0_n, x_mm, v_mm_s);
}

InverseResult sigmoidInverse(const SigmoidParams& p, double force_n, double x_mm, double v_mm_s,
                             double i_max_a) {
  if (p.fm_dependence == CurrentDependence::Saturating)
    return numericInverse([&](double i) { return sigmoidForce(p, i, x_mm, v_mm_s); }, force_n, i_max_a);
  const double u = v_mm_s + p.k_per_s * x_mm;
  const double s = std::tanh(0.5 * p.a_s_per_mm * u);
  const double f_zero = p.c1_n * s + p.c0_ns_per_mm * u + p.c2_n;  // force at I = 0
  const double gain = p.b1_n_per_a * s + p.b2_n_per_a;             // dF/dI
  return affineInverse(f_zero, gain, force_n, i_max_a);
}

}  // namespace mrknee::actuators

namespace mrknee::actuators {
ForceExtremes sinusoidalForceExtremes(const SigmoidParams& p, double current_a, double amplitude_mm, double freq_hz) {
  const double w = 2.0 * M_PI * freq_hz;
  ForceExtremes e{-INFINITY, INFINITY};
  const int n = 20000;  // 0.018 deg of phase: far finer than the law's features
  for (int i = 0; i < n; ++i) {
    const double t = i / (n * freq_hz);
    const double f = sigmoidForce(p, current_a, amplitude_mm * std::sin(w * t), amplitude_mm * w * std::cos(w * t));
    e.max_n = std::max(e.max_n, f);
    e.min_n = std::min(e.min_n, f);
  }
  return e;
}
}  // namespace mrknee::actuators
