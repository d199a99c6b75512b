#include "gaits/gait_reference.h"
#include "base/units.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrknee::gaits {

GaitReference::GaitReference(GaitCurves curves, double cycle_s) : curves_(std::move(curves)), cycle_s_(cycle_s) {
    if (!(cycle_s > 0.0) || !std::isfinite(cycle_s))
        throw std::invalid_argument("GaitReference: cycle time must be finite and > 0 s, got " +
                                    std::to_string(cycle_s));
}

double GaitReference::phase(double t) const {
    double p = std::fmod(t / cycle_s_, 1.0);  // in (-1, 1), sign of t
    if (p < 0.0) p += 1.0;
    if (p >= 1.0) p = 0.0;  // -tiny + 1 rounds to 1
    return p;
}

JointReference GaitReference::at(double t) const {
    if (t == memo_t_) return memo_;
    // d/dt = (1/cycle_s) d/dp, so the k-th time derivative scales by cycle_s^-k.
    const double p = phase(t);
    const double s1 = kRadPerDeg / cycle_s_, s2 = s1 / cycle_s_;
    const FourierSeries::Eval kn = curves_.knee_deg.eval(p);
    const FourierSeries::Eval th = thighAt(t);  // the same products as below
    memo_ = {th.value, th.d1, th.d2, kn.value * kRadPerDeg, kn.d1 * s1, kn.d2 * s2};
    memo_t_ = t;
    return memo_;
}

FourierSeries::Eval GaitReference::thighAt(double t) const {
    if (t == memo_t_) return {memo_.thigh, memo_.thigh_d, memo_.thigh_dd};
    if (t == thigh_t_) return thigh_;
    const double s1 = kRadPerDeg / cycle_s_, s2 = s1 / cycle_s_;
    const FourierSeries::Eval th = curves_.thigh_deg.eval(phase(t));
    thigh_ = {th.value * kRadPerDeg, th.d1 * s1, th.d2 * s2};
    thigh_t_ = t;
    return thigh_;
}

}  // namespace mrknee::gaits
