#include "actuators/identify.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "actuators/least_squares.h"

namespace mrknee::actuators {

namespace {

// A fitted parameter: its name and where it lives in DamperParams.
struct Param {
  const char* key;
  double& (*ref)(DamperParams&);
  bool force_like;  // scales with the force (for the start guess, see scaleStart)
};

#define MRKNEE_PARAM(KEY, FIELD, FORCE) Param{KEY, [](DamperParams& d) -> double& { return d.FIELD; }, FORCE}

// Stage 1: one current level, where every current-dependent quantity is a
// constant (its line's intercept with the slope set to zero).
std::vector<Param> levelParams(DamperModel m) {
  switch (m) {
    case DamperModel::Sigmoid:
      return {MRKNEE_PARAM("fm_n", law.c1_n, true), MRKNEE_PARAM("a_s_per_mm", law.a_s_per_mm, false),
              MRKNEE_PARAM("k_per_s", law.k_per_s, false), MRKNEE_PARAM("c0_ns_per_mm", law.c0_ns_per_mm, true),
              MRKNEE_PARAM("f0_n", law.c2_n, true)};
    case DamperModel::Bingham:
      return {MRKNEE_PARAM("fc_n", bingham.fc_a_n, true), MRKNEE_PARAM("c0_ns_per_mm", bingham.c0_a_ns_per_mm, true),
              MRKNEE_PARAM("f0_n", bingham.f0_n, true)};
    case DamperModel::BoucWen:
      return {MRKNEE_PARAM("alpha_n_per_mm", bouc_wen.alpha_a_n_per_mm, true),
              MRKNEE_PARAM("c0_ns_per_mm", bouc_wen.c0_a_ns_per_mm, true),
              MRKNEE_PARAM("c1_ns_per_mm", bouc_wen.c1_a_ns_per_mm, true),
              MRKNEE_PARAM("k1_n_per_mm", bouc_wen.k1_n_per_mm, true), MRKNEE_PARAM("x0_mm", bouc_wen.x0_mm, false)};
  }
  return {};
}

// Stage 3: the law across currents, named as the scenario keys below damper.
std::vector<Param> globalParams(DamperModel m, CurrentDependence dep) {
  switch (m) {
    case DamperModel::Sigmoid: {
      std::vector<Param> p{MRKNEE_PARAM("sigmoid.a_s_per_mm", law.a_s_per_mm, false),
                           MRKNEE_PARAM("sigmoid.k_per_s", law.k_per_s, false),
                           MRKNEE_PARAM("sigmoid.c0_ns_per_mm", law.c0_ns_per_mm, true),
                           MRKNEE_PARAM("sigmoid.b2_n_per_a", law.b2_n_per_a, true),
                           MRKNEE_PARAM("sigmoid.c2_n", law.c2_n, true)};
      if (dep == CurrentDependence::Linear) {
        p.push_back(MRKNEE_PARAM("sigmoid.b1_n_per_a", law.b1_n_per_a, true));
        p.push_back(MRKNEE_PARAM("sigmoid.c1_n", law.c1_n, true));
      } else {
        p.push_back(MRKNEE_PARAM("sigmoid.sat_b1_n_per_a", law.sat_b1_n_per_a, true));
        p.push_back(MRKNEE_PARAM("sigmoid.sat_c1_n", law.sat_c1_n, true));
        p.push_back(MRKNEE_PARAM("sigmoid.i_sat_a", law.i_sat_a, false));
      }
      return p;
    }
    case DamperModel::Bingham:
      return {MRKNEE_PARAM("bingham.fc_a_n", bingham.fc_a_n, true),
              MRKNEE_PARAM("bingham.fc_b_n_per_a", bingham.fc_b_n_per_a, true),
              MRKNEE_PARAM("bingham.c0_a_ns_per_mm", bingham.c0_a_ns_per_mm, true),
              MRKNEE_PARAM("bingham.c0_b_ns_per_mm_a", bingham.c0_b_ns_per_mm_a, true),
              MRKNEE_PARAM("bingham.f0_n", bingham.f0_n, true)};
    case DamperModel::BoucWen:
      return {MRKNEE_PARAM("bouc_wen.alpha_a_n_per_mm", bouc_wen.alpha_a_n_per_mm, true),
              MRKNEE_PARAM("bouc_wen.alpha_b_n_per_mm_a", bouc_wen.alpha_b_n_per_mm_a, true),
              MRKNEE_PARAM("bouc_wen.c0_a_ns_per_mm", bouc_wen.c0_a_ns_per_mm, true),
              MRKNEE_PARAM("bouc_wen.c0_b_ns_per_mm_a", bouc_wen.c0_b_ns_per_mm_a, true),
              MRKNEE_PARAM("bouc_wen.c1_a_ns_per_mm", bouc_wen.c1_a_ns_per_mm, true),
              MRKNEE_PARAM("bouc_wen.c1_b_ns_per_mm_a", bouc_wen.c1_b_ns_per_mm_a, true),
              MRKNEE_PARAM("bouc_wen.k1_n_per_mm", bouc_wen.k1_n_per_mm, true),
              MRKNEE_PARAM("bouc_wen.x0_mm", bouc_wen.x0_mm, false)};
  }
  return {};
}
// What fit_shape frees in the joint stage. Not Bouc-Wen's A: z -> z / s with
// (alpha, gamma, beta, A) -> (alpha s, gamma s, beta s, A / s) gives the same
// force for every s (for any n: gamma and beta scale by s^(n-1)), so A is
// redundant once alpha, gamma and beta are free (Ma, Zhang and Xu 2004, J. Appl.
// Mech. 71(3):342-349); the test ShapeParametersRecoveredWithoutNoise found
// that family with A free, residual 1e-14 N, parameters 6 % off.
std::vector<Param> shapeParams(DamperModel m) {
  switch (m) {
    case DamperModel::Sigmoid: return {};
    case DamperModel::Bingham: return {MRKNEE_PARAM("bingham.v_smooth_mm_s", bingham.v_smooth_mm_s, false)};
    case DamperModel::BoucWen:
      return {MRKNEE_PARAM("bouc_wen.k0_n_per_mm", bouc_wen.k0_n_per_mm, true),
              MRKNEE_PARAM("bouc_wen.gamma_per_mm_n", bouc_wen.gamma_per_mmn, false),
              MRKNEE_PARAM("bouc_wen.beta_per_mm_n", bouc_wen.beta_per_mmn, false)};
  }
  return {};
}
#undef MRKNEE_PARAM

// The law at one current with its current dependence folded into constants.
DamperParams atCurrent(const DamperParams& d, double i) {
  DamperParams c = d;
  auto& s = c.law;
  s.c1_n = sigmoidFm(d.law, i);
  s.c2_n = d.law.b2_n_per_a * i + d.law.c2_n;
  s.b1_n_per_a = s.b2_n_per_a = 0;
  s.fm_dependence = CurrentDependence::Linear;
  auto& b = c.bingham;
  b.fc_a_n += b.fc_b_n_per_a * i;
  b.c0_a_ns_per_mm += b.c0_b_ns_per_mm_a * i;
  b.fc_b_n_per_a = b.c0_b_ns_per_mm_a = 0;
  auto& w = c.bouc_wen;
  w.alpha_a_n_per_mm += w.alpha_b_n_per_mm_a * i;
  w.c0_a_ns_per_mm += w.c0_b_ns_per_mm_a * i;
  w.c1_a_ns_per_mm += w.c1_b_ns_per_mm_a * i;
  w.alpha_b_n_per_mm_a = w.c0_b_ns_per_mm_a = w.c1_b_ns_per_mm_a = 0;
  return c;
}

struct Subset {
  DamperMotion motion;
  std::vector<double> force;
  std::vector<size_t> starts, rows;  // segment starts (in the subset), original row indices
};

// A parameter's range, [-inf, inf] without one: a per-level value takes the range
// of the law's key stored in the same field (its intercept, e.g. k1, c0_a).
struct Range {
  double lo = -INFINITY, hi = INFINITY;
};
Range rangeOf(const Param& p, const IdentifyOptions& o) {
  Range r;
  if (!o.bounds) return r;
  DamperParams probe;
  std::vector<Param> all = globalParams(o.model, o.fm_dependence);
  for (const Param& s : shapeParams(o.model)) all.push_back(s);
  for (const Param& g : all)
    if (&g.ref(probe) == &p.ref(probe) && o.bounds(g.key, r.lo, r.hi)) break;
  return r;
}

// Levenberg-Marquardt inside the keys' ranges by an active set: a value that
// leaves its range is held at the nearer end and the others are refitted, until
// none leaves (at most once per parameter). `at_bound` says which were held.
LeastSquaresFit fit(const std::vector<Param>& params, DamperParams& d, const Subset& data, const IdentifyOptions& o,
                    std::vector<bool>& at_bound) {
  const size_t n = params.size();
  std::vector<Range> range;
  for (const Param& p : params) range.push_back(rangeOf(p, o));
  at_bound.assign(n, false);
  for (size_t j = 0; j < n; ++j)  // a start outside the range starts at its end
    params[j].ref(d) = std::clamp(params[j].ref(d), range[j].lo, range[j].hi);
  LeastSquaresFit full;
  for (size_t pass = 0; pass <= n; ++pass) {
    std::vector<size_t> free;
    for (size_t j = 0; j < n; ++j)
      if (!at_bound[j]) free.push_back(j);
    Eigen::VectorXd p0(free.size());
    for (size_t j = 0; j < free.size(); ++j) p0[j] = params[free[j]].ref(d);
    auto residuals = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r) {
      DamperParams t = d;
      for (size_t j = 0; j < free.size(); ++j) params[free[j]].ref(t) = p[j];
      const std::vector<double> f = forcesAlong(t, data.motion, data.starts);
      for (size_t k = 0; k < f.size(); ++k) r[k] = f[k] - data.force[k];
    };
    const LeastSquaresFit result = free.empty() ? LeastSquaresFit{} : leastSquares(residuals, p0, static_cast<int>(data.force.size()));
    full = result;
    full.params = Eigen::VectorXd(n), full.std_errors = Eigen::VectorXd::Zero(n);
    bool left = false;
    for (size_t j = 0; j < free.size(); ++j) {
      const size_t k = free[j];
      const double v = result.params[j];
      full.std_errors[k] = result.std_errors[j];
      if (v < range[k].lo || v > range[k].hi) {
        params[k].ref(d) = v < range[k].lo ? range[k].lo : range[k].hi;
        at_bound[k] = left = true;
      } else {
        params[k].ref(d) = v;
      }
    }
    for (size_t j = 0; j < n; ++j) full.params[j] = params[j].ref(d);
    if (!left) break;
    if (pass == n || free.empty()) {  // every value held: the forces at the bounds
      const std::vector<double> f = forcesAlong(d, data.motion, data.starts);
      Eigen::VectorXd r(data.force.size());
      for (size_t k = 0; k < f.size(); ++k) r[k] = f[k] - data.force[k];
      full.residuals = r, full.rms = std::sqrt(r.squaredNorm() / r.size());
      full.max_abs = r.cwiseAbs().maxCoeff(&full.worst_index);
      break;
    }
  }
  return full;
}

// A start that has the data's size of force: the start law's force parameters
// scaled by the least-squares factor between its forces and the measured ones.
// (A damper of another size would otherwise start LM far from its basin.)
void scaleStart(const std::vector<Param>& params, DamperParams& d, const Subset& data) {
  const std::vector<double> f = forcesAlong(d, data.motion, data.starts);
  double fy = 0, ff = 0;
  for (size_t k = 0; k < f.size(); ++k) fy += f[k] * data.force[k], ff += f[k] * f[k];
  if (!(ff > 0) || !(fy > 0)) return;
  for (const Param& p : params)
    if (p.force_like) p.ref(d) *= fy / ff;
}

std::vector<FittedValue> values(const std::vector<Param>& params, const LeastSquaresFit& f,
                                const std::vector<bool>& at_bound) {
  std::vector<FittedValue> v;
  for (size_t j = 0; j < params.size(); ++j) v.push_back({params[j].key, f.params[j], f.std_errors[j], at_bound[j]});
  return v;
}

double mean(const std::vector<double>& x) { return std::accumulate(x.begin(), x.end(), 0.0) / x.size(); }

// Stage 2: from the per-level values to the law across currents.
void currentDependence(DamperParams& d, DamperModel m, CurrentDependence dep, const std::vector<LevelFit>& levels,
                       std::vector<FittedValue>& lines) {
  std::vector<double> i;
  for (const auto& l : levels) i.push_back(l.current_a);
  auto column = [&levels](size_t j) {
    std::vector<double> c;
    for (const auto& l : levels) c.push_back(l.values[j].value);
    return c;
  };
  auto line = [&](size_t j, const char* slope_key, const char* intercept_key, double& slope, double& intercept) {
    const LineFit f = fitLine(i, column(j));
    slope = f.slope, intercept = f.intercept;
    lines.push_back({slope_key, slope, 0});
    lines.push_back({intercept_key, intercept, 0});
  };
  auto average = [&](size_t j, const char* key, double& into) {
    into = mean(column(j));
    lines.push_back({key, into, 0});
  };
  switch (m) {
    case DamperModel::Sigmoid: {
      auto& s = d.law;
      s.fm_dependence = CurrentDependence::Linear;
      line(0, "sigmoid.b1_n_per_a", "sigmoid.c1_n", s.b1_n_per_a, s.c1_n);
      average(1, "sigmoid.a_s_per_mm", s.a_s_per_mm);
      average(2, "sigmoid.k_per_s", s.k_per_s);
      average(3, "sigmoid.c0_ns_per_mm", s.c0_ns_per_mm);
      line(4, "sigmoid.b2_n_per_a", "sigmoid.c2_n", s.b2_n_per_a, s.c2_n);
      if (dep == CurrentDependence::Saturating) {
        // Fm = c1s + b1s Is tanh(I / Is) through the levels' Fm, from the line and
        // a saturation current of the order of the tested range.
        s.fm_dependence = CurrentDependence::Saturating;
        const std::vector<double> fm = column(0);
        auto r = [&](const Eigen::VectorXd& q, Eigen::VectorXd& out) {
          SigmoidParams t = s;
          t.sat_b1_n_per_a = q[0], t.sat_c1_n = q[1], t.i_sat_a = q[2];
          for (size_t k = 0; k < i.size(); ++k) out[k] = sigmoidFm(t, i[k]) - fm[k];
        };
        const double i_top = *std::max_element(i.begin(), i.end());
        const LeastSquaresFit f = leastSquares(r, Eigen::Vector3d(s.b1_n_per_a, s.c1_n, std::max(i_top, 0.1)), i.size());
        if (i.size() > 3 && f.params.allFinite() && f.params[2] > 0) {
          s.sat_b1_n_per_a = f.params[0], s.sat_c1_n = f.params[1], s.i_sat_a = f.params[2];
        } else {  // too few levels to bend the line: start from it, nearly straight
          s.sat_b1_n_per_a = s.b1_n_per_a, s.sat_c1_n = s.c1_n, s.i_sat_a = 1e3 * std::max(i_top, 0.1);
        }
        lines.push_back({"sigmoid.sat_b1_n_per_a", s.sat_b1_n_per_a, 0});
        lines.push_back({"sigmoid.sat_c1_n", s.sat_c1_n, 0});
        lines.push_back({"sigmoid.i_sat_a", s.i_sat_a, 0});
      }
      break;
    }
    case DamperModel::Bingham: {
      auto& b = d.bingham;
      line(0, "bingham.fc_b_n_per_a", "bingham.fc_a_n", b.fc_b_n_per_a, b.fc_a_n);
      line(1, "bingham.c0_b_ns_per_mm_a", "bingham.c0_a_ns_per_mm", b.c0_b_ns_per_mm_a, b.c0_a_ns_per_mm);
      average(2, "bingham.f0_n", b.f0_n);
      break;
    }
    case DamperModel::BoucWen: {
      auto& w = d.bouc_wen;
      line(0, "bouc_wen.alpha_b_n_per_mm_a", "bouc_wen.alpha_a_n_per_mm", w.alpha_b_n_per_mm_a, w.alpha_a_n_per_mm);
      line(1, "bouc_wen.c0_b_ns_per_mm_a", "bouc_wen.c0_a_ns_per_mm", w.c0_b_ns_per_mm_a, w.c0_a_ns_per_mm);
      line(2, "bouc_wen.c1_b_ns_per_mm_a", "bouc_wen.c1_a_ns_per_mm", w.c1_b_ns_per_mm_a, w.c1_a_ns_per_mm);
      average(3, "bouc_wen.k1_n_per_mm", w.k1_n_per_mm);
      average(4, "bouc_wen.x0_mm", w.x0_mm);
      break;
    }
  }
}

}  // namespace

std::vector<size_t> currentSegments(const std::vector<double>& current, double tol) {
  std::vector<size_t> starts;
  for (size_t k = 0; k < current.size(); ++k)
    if (k == 0 || std::abs(current[k] - current[starts.back()]) > tol) starts.push_back(k);
  return starts;
}

IdentifyResult identifyDamper(const DamperMotion& m, const std::vector<double>& force, const IdentifyOptions& o) {
  if (force.size() != m.size()) throw std::invalid_argument("identify: as many forces as rows are needed");
  const std::vector<size_t> segs = currentSegments(m.current_a, o.current_tolerance_a);
  // Levels: segments whose currents agree within the tolerance, in rising current.
  std::vector<std::vector<size_t>> levels;  // segment indices
  std::vector<double> level_current;
  std::vector<size_t> order(segs.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return m.current_a[segs[a]] < m.current_a[segs[b]]; });
  for (size_t sidx : order) {
    const double c = m.current_a[segs[sidx]];
    if (levels.empty() || c - level_current.back() > o.current_tolerance_a) {
      levels.push_back({});
      level_current.push_back(c);
    }
    levels.back().push_back(sidx);
  }
  if (levels.size() < 2 && !o.joint_only)
    throw std::invalid_argument("the record has one current level: at least two are needed for the current dependence");

  IdentifyResult res;
  res.damper = o.start;
  res.damper.model = o.model;
  const std::vector<Param> lp = levelParams(o.model);
  std::vector<size_t> seg_end(segs.size());
  for (size_t s = 0; s < segs.size(); ++s) seg_end[s] = s + 1 < segs.size() ? segs[s + 1] : m.size();

  for (size_t l = 0; l < levels.size() && !o.joint_only; ++l) {
    Subset sub;
    double i_sum = 0;
    for (size_t sidx : levels[l]) {
      sub.starts.push_back(sub.rows.size());
      for (size_t k = segs[sidx]; k < seg_end[sidx]; ++k) {
        sub.rows.push_back(k);
        sub.motion.t_s.push_back(m.t_s[k]);
        sub.motion.x_mm.push_back(m.x_mm[k]);
        sub.motion.v_mm_s.push_back(m.v_mm_s[k]);
        sub.motion.current_a.push_back(m.current_a[k]);
        sub.force.push_back(force[k]);
        i_sum += m.current_a[k];
      }
    }
    if (sub.rows.size() <= lp.size() + 1)
      throw std::invalid_argument("the level at " + std::to_string(level_current[l]) + " A has " +
                                  std::to_string(sub.rows.size()) + " rows: too few for its " +
                                  std::to_string(lp.size()) + " parameters");
    LevelFit lf;
    lf.current_a = i_sum / sub.rows.size();
    lf.rows = sub.rows.size();
    DamperParams d = atCurrent(res.damper, lf.current_a);
    scaleStart(lp, d, sub);
    std::vector<bool> held;
    const LeastSquaresFit f = fit(lp, d, sub, o, held);
    lf.values = values(lp, f, held);
    lf.rms_n = f.rms, lf.max_abs_n = f.max_abs, lf.converged = f.converged;
    res.levels.push_back(lf);
  }

  Subset all;
  all.motion = m;
  all.force = force;
  all.starts = segs;
  std::vector<Param> gp = globalParams(o.model, o.fm_dependence);
  if (o.fit_shape)
    for (const Param& p : shapeParams(o.model)) gp.push_back(p);
  if (o.joint_only) {
    res.damper.law.fm_dependence = o.fm_dependence;
    scaleStart(gp, res.damper, all);
  } else {
    currentDependence(res.damper, o.model, o.fm_dependence, res.levels, res.lines);
  }
  std::vector<bool> held;
  const LeastSquaresFit f = fit(gp, res.damper, all, o, held);
  res.values = values(gp, f, held);
  res.fitted_force_n = forcesAlong(res.damper, m, segs);
  res.rms_n = f.rms, res.max_abs_n = f.max_abs, res.worst_row = f.worst_index, res.converged = f.converged;
  return res;
}

}  // namespace mrknee::actuators
