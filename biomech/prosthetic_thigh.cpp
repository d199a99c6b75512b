#include "biomech/prosthetic_thigh.h"

#include <cmath>

namespace mrknee::biomech {

using Eval = gaits::FourierSeries::Eval;

namespace {
// Quintic smoothstep from 0 at u = 0 to 1 at u = 1: C2, so the thigh Motion's q''
// is continuous (its derivatives are zero at both ends).
Eval smoothstep(double u) {
  if (u <= 0) return {0, 0, 0};
  if (u >= 1) return {1, 0, 0};
  return {u * u * u * (10 - 15 * u + 6 * u * u), 30 * u * u * (1 - 2 * u + u * u), 60 * u * (1 - 3 * u + 2 * u * u)};
}
}  // namespace

ProstheticThigh::ProstheticThigh(const Scenario& sc, const gaits::GaitReference& reference)
    : ref_(reference), lt_(sc.thigh.length_m), ls_(sc.shank.length_m), enabled_(sc.walk.stance_thigh == StanceThigh::LegLine),
      release0_(sc.walk.thigh_release_start_pct / 100), release1_(sc.walk.thigh_release_end_pct / 100),
      catch0_(withModeDefaults(sc).walk.thigh_catch_start_pct / 100) {}

Eval ProstheticThigh::weight(double p) const {
  // 1 from heel strike to the release, down to 0 by its end, up again from the
  // catch to 1 at the next heel strike (phase 1).
  if (p < release1_) {
    const Eval s = smoothstep((p - release0_) / (release1_ - release0_));
    const double k = 1 / (release1_ - release0_);
    return {1 - s.value, -s.d1 * k, -s.d2 * k * k};
  }
  const Eval s = smoothstep((p - catch0_) / (1 - catch0_));
  const double k = 1 / (1 - catch0_);
  return {s.value, s.d1 * k, s.d2 * k * k};
}

Eval ProstheticThigh::legLine(double t) const {
  // phi = atan2(X, Y), X = lt sin(th) + ls sin(sg), Y = lt cos(th) + ls cos(sg),
  // sg = th - kappa the shank. Its derivatives in closed form:
  // phi' = N / D with N = lt^2 th' + ls^2 sg' + lt ls (th' + sg') cos(kappa),
  // D = |hip to ankle|^2 = lt^2 + ls^2 + 2 lt ls cos(kappa).
  const gaits::JointReference r = ref_.at(t);
  const double th = r.thigh, sg = r.shank(), k = r.knee, k_d = r.knee_d;
  const double th_d = r.thigh_d, sg_d = r.shank_d(), th_dd = r.thigh_dd, sg_dd = r.shank_dd();
  const double c = std::cos(k), sn = std::sin(k), m = lt_ * ls_;
  const double phi = std::atan2(lt_ * std::sin(th) + ls_ * std::sin(sg), lt_ * std::cos(th) + ls_ * std::cos(sg));
  const double D = lt_ * lt_ + ls_ * ls_ + 2 * m * c, D_d = -2 * m * sn * k_d;
  const double N = lt_ * lt_ * th_d + ls_ * ls_ * sg_d + m * (th_d + sg_d) * c;
  const double N_d = lt_ * lt_ * th_dd + ls_ * ls_ * sg_dd + m * ((th_dd + sg_dd) * c - (th_d + sg_d) * sn * k_d);
  return {phi, N / D, (N_d * D - N * D_d) / (D * D)};
}

Eval ProstheticThigh::at(double t) const {
  if (!enabled_) return ref_.thighAt(t);
  const double T = ref_.cycleTime();
  const Eval w0 = weight(ref_.phase(t));
  if (w0.value == 0 && w0.d1 == 0 && w0.d2 == 0) return ref_.thighAt(t);
  const Eval w{w0.value, w0.d1 / T, w0.d2 / (T * T)};  // in time
  // One evaluation of the reference serves the thigh and the leg line (thighAt
  // gives the same products: gaits/gait_reference.cpp).
  const Eval leg = legLine(t);
  const gaits::JointReference r = ref_.at(t);
  const Eval th{r.thigh, r.thigh_d, r.thigh_dd};
  const Eval d{leg.value - th.value, leg.d1 - th.d1, leg.d2 - th.d2};
  return {th.value + w.value * d.value, th.d1 + w.d1 * d.value + w.value * d.d1,
          th.d2 + w.d2 * d.value + 2 * w.d1 * d.d1 + w.value * d.d2};
}

}  // namespace mrknee::biomech
