// A gait's curves played back in time: reference angles with exact time derivatives.
#pragma once

#include <cmath>

#include "gaits/gait_curves.h"

namespace mrknee::gaits {

// Reference joint state at one instant, in radians (SI, as Simbody wants).
struct JointReference {
    double thigh, thigh_d, thigh_dd;  // thigh from downward vertical, forward +: rad, rad/s, rad/s^2
    double knee, knee_d, knee_dd;     // knee flexion, flexed +

    // Shank from the downward vertical, forward + (the controller's theta2): thigh minus flexion.
    double shank() const { return thigh - knee; }
    double shank_d() const { return thigh_d - knee_d; }
    double shank_dd() const { return thigh_dd - knee_dd; }
};

// Plays `curves` with cycle time cycle_s (which may differ from the measured stride time, to
// walk the same shape faster or slower). t = 0 is heel strike; time before 0 wraps periodically.
class GaitReference {
public:
    GaitReference(GaitCurves curves, double cycle_s);  // throws std::invalid_argument unless cycle_s > 0

    double phase(double t) const;  // in [0, 1)
    double gaitPercent(double t) const { return 100.0 * phase(t); }
    JointReference at(double t) const;
    // The thigh alone (rad, rad/s, rad/s^2): what a hip Motion needs, at half the cost of at().
    FourierSeries::Eval thighAt(double t) const;

    double cycleTime() const { return cycle_s_; }
    const GaitCurves& curves() const { return curves_; }

private:
    GaitCurves curves_;
    double cycle_s_;
    // The last at(): a controller sample asks for the reference at one time from
    // the law, the thigh sensor and the recorder. A memo of a pure function of t,
    // bit-identical; it makes a GaitReference unfit to share between threads
    // (each run builds its own).
    mutable double memo_t_ = NAN;
    mutable JointReference memo_{};
    mutable double thigh_t_ = NAN;  // the last thighAt() (a hip Motion asks before the sample does)
    mutable FourierSeries::Eval thigh_{};
};

}  // namespace mrknee::gaits
