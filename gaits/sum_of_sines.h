// The seed paper's gait representation: a sum of free-frequency sines (Zuo et al. eq. 1-2), the
// seed's own Table 2 as printed, and a refit of that form to measured data.
#pragma once

#include "gaits/fourier.h"
#include "gaits/gait_curves.h"

#include <string>
#include <vector>

namespace mrknee::gaits {

// y(x) = sum_i amp_i sin(freq_i x + phase_i), x = w t (Matlab's "sin6" model when 6 terms). Unlike a
// FourierSeries the frequencies are free, so the curve need not be periodic in the gait cycle.
struct SumOfSines {
    struct Term {
        double amp, freq, phase;  // a1i, a2i, a3i of eq. (1)
    };
    std::vector<Term> terms;

    // value and exact derivatives with respect to the argument x (times w, w^2 for time)
    FourierSeries::Eval eval(double x) const;
    double value(double x) const { return eval(x).value; }
};

// The two readings of "w is the movement frequency with a value of 1 Hz; t is the time with a value
// of 1 s" (seed, below eq. 2) that the tests check. In both, t runs 0..1 s over one gait cycle.
enum class SeedTimeReading {
    kOmegaTwoPi,  // w = 2 pi rad/s (1 Hz as an angular frequency): argument a2i * 2 pi * t
    kOmegaOne,    // w = 1 rad/s (the number 1 put in the formula): argument a2i * t, t in s
};

inline constexpr const char* kSeedGaitName = "zuo2021-table2";

// A gait given by sums of sines in time: theta1 = thigh, theta2 = calf (shank), both from the
// vertical in degrees; knee flexion = theta1 - theta2 (seed, Figure 1 and eq. 3).
struct SumOfSinesGait {
    std::string name, description, citation, licence;
    SumOfSines theta1_deg, theta2_deg;
    double omega = 1.0;    // rad/s: x = omega t
    double cycle_s = 1.0;  // one gait cycle is t in [0, cycle_s)

    // degrees, deg/s, deg/s^2 at time t (not wrapped: the sums are not periodic)
    FourierSeries::Eval thigh(double t) const;
    FourierSeries::Eval shank(double t) const;
    FourierSeries::Eval knee(double t) const;  // theta1 - theta2
    // Least-squares projection of one cycle onto a FourierSeries in phase, for GaitReference. The
    // sums do not close at 0/100 %, so the projection smooths that seam (its error is in description).
    GaitCurves toGaitCurves(int harmonics = 8) const;
};

// Built-in source "zuo2021-table2": eq. (1)-(2) with Table 2 exactly as printed in the seed
// (seeds/000_30af3f0671c34fc6.txt). Known not to reproduce the extremes the seed's text states
// (see design/MODEL.md "The seed's gait fit (Table 2)"): kept to document that, not for driving.
SumOfSinesGait zuo2021Table2(SeedTimeReading reading = SeedTimeReading::kOmegaTwoPi);

struct SumOfSinesFit {
    SumOfSines series;
    double rms = 0.0;  // over the samples, same unit as y
    int evaluations = 0;
    int status = 0;  // Eigen::LevenbergMarquardtSpace::Status
};

// Nonlinear least-squares fit of `terms` sines to samples (x[i], y[i]), x in [0, period) being one
// cycle (e.g. phase with period 1, or time with period = stride time). Starting point: the linear
// Fourier fit with terms-1 harmonics, written as sines at frequencies 2 pi k / period, plus one sine of
// frequency 0 and phase pi/2 that carries the mean (the seed's form has no constant; its Table 2 uses
// low-frequency sines, e.g. b2,5 = 0.2002, for the same purpose). Levenberg-Marquardt then frees all
// amplitudes, frequencies and phases, so the result is never worse than that Fourier fit.
// Throws std::invalid_argument for terms < 1, size mismatch, too few (< 3 terms) or non-finite samples.
// `start`, when given (and of `terms` terms), replaces the Fourier starting point: a
// gait given in this form (the seed's Table 2) starts from its own terms, where the
// Fourier start's free frequencies run away (issue 13).
SumOfSinesFit fitSumOfSines(const std::vector<double>& x, const std::vector<double>& y, int terms = 6,
                            double period = 1.0, const SumOfSines* start = nullptr);

}  // namespace mrknee::gaits
