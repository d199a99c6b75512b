// Truncated Fourier series in gait phase, and its least-squares fit.
#pragma once

#include <vector>

namespace mrknee::gaits {

// y(p) = a0 + sum_{k=1..N} a[k-1] cos(2 pi k p) + b[k-1] sin(2 pi k p), period 1 in phase p.
// A gait cycle is periodic, so a Fourier series is the natural smooth basis: it has
// exact derivatives of every order (needed for a Simbody Motion's q, q', q'').
struct FourierSeries {
    double a0 = 0.0;
    std::vector<double> a, b;  // a[k-1], b[k-1] belong to harmonic k; same length

    // value, dy/dp and d2y/dp2 at one phase (shares the trig evaluations)
    struct Eval {
        double value, d1, d2;
    };

    int harmonics() const { return static_cast<int>(a.size()); }
    Eval eval(double p) const;
    double value(double p) const { return eval(p).value; }
    double d1(double p) const { return eval(p).d1; }
    double d2(double p) const { return eval(p).d2; }
};

// Linear least-squares fit of a series with `harmonics` harmonics to samples (phase[i], y[i]).
// Throws std::invalid_argument on size mismatch, negative harmonics, fewer samples than the
// 2N+1 unknowns, non-finite values, or phases that do not determine the coefficients.
FourierSeries fitFourier(const std::vector<double>& phase, const std::vector<double>& y, int harmonics);

}  // namespace mrknee::gaits
