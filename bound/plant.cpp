#include "bound/plant.h"

#include <unsupported/Eigen/AutoDiff>

#include <algorithm>
#include <cmath>

#include "actuators/law_templates.h"
#include "biomech/knee_torque.h"
#include "controllers/shank_dynamics.h"
#include "geometry/geometry.h"

namespace mrknee::bound {

namespace {
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;
double valueOf(double v) { return v; }
double valueOf(const Ad& v) { return v.value(); }
}  // namespace

Plant::Plant(const biomech::Scenario& resolved, int substeps)
    : s_(resolved), m_(std::max(1, substeps)), stations_(geometry::stationsOf(resolved.linkage)),
      damper_(biomech::scaledDamper(resolved)) {
  dt_ = 1.0 / s_.controller.rate_hz;
  h_ = dt_ / m_;
  const double duration = s_.sim.cycles * s_.gait.cycle_s;
  // run() records the samples before the end: t_k = k dt < duration.
  n_ = static_cast<int>(std::ceil(duration * s_.controller.rate_hz - 1e-9));
  ideal_torque_ = s_.controller.actuator == biomech::Actuator::IdealTorque;
  damper_on_ = damper_.enabled && !ideal_torque_;
  const gaits::GaitReference ref(biomech::resolveGait(s_).curves, s_.gait.cycle_s);
  const bool locked = s_.hip.motion == biomech::HipMotionKind::Locked;
  thigh_.resize(static_cast<size_t>(n_) * 2 * m_ + 1);
  disturb_.resize(thigh_.size());
  for (size_t j = 0; j < thigh_.size(); ++j) {
    // The same time as Simbody's: the sample time plus the stage's offset.
    const int k = static_cast<int>(j / (2 * m_)), r = static_cast<int>(j % (2 * m_));
    const double t = k * dt_ + r * 0.5 * h_;
    const gaits::FourierSeries::Eval e = locked ? gaits::FourierSeries::Eval{s_.hip.locked_rad, 0, 0} : ref.thighAt(t);
    thigh_[j] = {e.value, e.d1, e.d2};
    disturb_[j] = biomech::disturbanceTorque(s_.disturbance, t);
  }
  knee_ref_.resize(n_);
  gait_pct_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    knee_ref_[k] = ref.at(k * dt_).knee;
    gait_pct_[k] = ref.gaitPercent(k * dt_);
  }
  // KneeModel::initialState: the knee on its reference plus the scenario's
  // offset, its rate on the reference's, the coil at its initial current.
  const gaits::JointReference r0 = ref.at(0.0);
  const Table th0 = thigh_[0];
  x0_ = State3(th0.value - (r0.knee + s_.initial_knee_offset_rad), th0.d1 - r0.knee_d,
               std::clamp(damper_.initial_current_a, 0.0, damper_.i_max_a));
}

template <class T>
T Plant::accel(int j, const T& th2, const T& w2, const T& current, const T& c) const {
  const Table& th = thigh_[j];
  const biomech::Scenario& s = s_;
  const T q = th2 - th.value, qd = w2 - th.d1;  // the knee pin's coordinate: -flexion
  T torque = T(disturb_[j]) + (ideal_torque_ ? c : T(0.0));
  if (damper_on_) {
    T l, arm;
    geometry::damperLengthAndArm(stations_, T(-q), l, arm);
    const T x_mm = 1e3 * (l - damper_.ref_length_m), v_mm_s = 1e3 * (arm * -qd);
    T f;
    if (damper_.model == actuators::DamperModel::Bingham)
      f = actuators::binghamForceT(damper_.bingham, current, v_mm_s);
    else
      f = actuators::sigmoidForceT(damper_.law, current, x_mm, v_mm_s);
    torque += f * arm;  // dl/dq = -arm: Q = -F dl/dq
  }
  if (s.knee_stops.enabled) {
    // Force::MobilityLinearStop: linear in the violation, Hunt-Crossley-like
    // dissipation, never a pull.
    const double k = s.knee_stops.stiffness_nm_per_rad, d = s.knee_stops.dissipation_s_per_rad;
    const double q_high = -s.knee_stops.extension_rad, q_low = -s.knee_stops.flexion_rad;
    if (valueOf(q) > q_high) {
      const T f = -k * (q - q_high) * (1.0 + d * qd);
      if (valueOf(f) < 0) torque += f;
    } else if (valueOf(q) < q_low) {
      const T f = -k * (q - q_low) * (1.0 - d * qd);
      if (valueOf(f) > 0) torque += f;
    }
  }
  // The laws' equation (controllers/shank_dynamics.h), on the plant's own body.
  const controllers::ShankBody body{s.thigh.length_m, s.shank.mass_kg, s.shank.com_m, s.shank.inertia_kgm2,
                                    s.gravity_m_s2};
  return controllers::shankAcceleration(controllers::shankTermsOf(body, th.value, th2, th.d1), torque, th.d2);
}

template <class T>
void Plant::advance(T& th2, T& w2, T& i, const T& c, int k) const {
  const double tau = damper_.tau_s;
  // The coil current at an offset from the sample: the lag's exact solution.
  auto current = [&](double offset) -> T {
    if (ideal_torque_) return i;
    if (tau <= 0) return c;
    return c + (i - c) * std::exp(-offset / tau);
  };
  for (int r = 0; r < m_; ++r) {
    const int j = stage(k, 2 * r);
    const double o = r * h_;
    const T i0 = current(o), i1 = current(o + 0.5 * h_), i2 = current(o + h_);
    const T k1q = w2, k1u = accel(j, th2, w2, i0, c);
    const T k2q = w2 + 0.5 * h_ * k1u, k2u = accel(j + 1, T(th2 + 0.5 * h_ * k1q), k2q, i1, c);
    const T k3q = w2 + 0.5 * h_ * k2u, k3u = accel(j + 1, T(th2 + 0.5 * h_ * k2q), k3q, i1, c);
    const T k4q = w2 + h_ * k3u, k4u = accel(j + 2, T(th2 + h_ * k3q), k4q, i2, c);
    th2 = th2 + h_ / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    w2 = w2 + h_ / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
  }
  i = current(dt_);
}

State3 Plant::step(const State3& x, double c, int k) const {
  double th2 = x[0], w2 = x[1], i = x[2];
  advance(th2, w2, i, c, k);
  return State3(th2, w2, i);
}

State3 Plant::step(const State3& x, double c, int k, Eigen::Matrix3d& A, Eigen::Vector3d& b) const {
  using D = Eigen::Matrix<double, 4, 1>;
  Ad th2(x[0], D::Unit(0)), w2(x[1], D::Unit(1)), i(x[2], D::Unit(2));
  const Ad cc(c, D::Unit(3));
  advance(th2, w2, i, cc, k);
  const Ad* out[3] = {&th2, &w2, &i};
  for (int r = 0; r < 3; ++r) {
    A.row(r) = out[r]->derivatives().head<3>().transpose();
    b[r] = out[r]->derivatives()[3];
  }
  return State3(th2.value(), w2.value(), i.value());
}

}  // namespace mrknee::bound
