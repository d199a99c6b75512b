#include "gaits/sum_of_sines.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>
#include <stdexcept>
#include <string>

namespace mrknee::gaits {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kHalfPi = 1.5707963267948966192313216916398;

// Residuals r_i = model(x_i) - y_i over parameters [amp, freq, phase] per term, with the exact Jacobian.
struct SinesResidual {
    using Scalar = double;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;

    const std::vector<double>& x;
    const std::vector<double>& y;
    int terms;

    int inputs() const { return 3 * terms; }
    int values() const { return static_cast<int>(x.size()); }

    int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
        for (int i = 0; i < values(); ++i) {
            double v = 0.0;
            for (int k = 0; k < terms; ++k) v += p(3 * k) * std::sin(p(3 * k + 1) * x[i] + p(3 * k + 2));
            r(i) = v - y[i];
        }
        return 0;
    }
    int df(const Eigen::VectorXd& p, Eigen::MatrixXd& J) const {
        for (int i = 0; i < values(); ++i)
            for (int k = 0; k < terms; ++k) {
                const double arg = p(3 * k + 1) * x[i] + p(3 * k + 2);
                const double s = std::sin(arg), c = std::cos(arg);
                J(i, 3 * k) = s;
                J(i, 3 * k + 1) = p(3 * k) * x[i] * c;
                J(i, 3 * k + 2) = p(3 * k) * c;
            }
        return 0;
    }
};

SumOfSines unpack(const Eigen::VectorXd& p, int terms) {
    SumOfSines s;
    for (int k = 0; k < terms; ++k) s.terms.push_back({p(3 * k), p(3 * k + 1), p(3 * k + 2)});
    return s;
}
}  // namespace

FourierSeries::Eval SumOfSines::eval(double x) const {
    FourierSeries::Eval e{0.0, 0.0, 0.0};
    for (const Term& t : terms) {
        const double s = std::sin(t.freq * x + t.phase), c = std::cos(t.freq * x + t.phase);
        e.value += t.amp * s;
        e.d1 += t.amp * t.freq * c;
        e.d2 -= t.amp * t.freq * t.freq * s;
    }
    return e;
}

SumOfSinesFit fitSumOfSines(const std::vector<double>& x, const std::vector<double>& y, int terms, double period,
                            const SumOfSines* start) {
    if (terms < 1) throw std::invalid_argument("fitSumOfSines: terms must be >= 1, got " + std::to_string(terms));
    if (!(period > 0.0) || !std::isfinite(period))
        throw std::invalid_argument("fitSumOfSines: period must be finite and > 0");
    if (x.size() != y.size())
        throw std::invalid_argument("fitSumOfSines: x has " + std::to_string(x.size()) + " samples but y has " +
                                    std::to_string(y.size()));
    if (x.size() < 3 * static_cast<std::size_t>(terms))
        throw std::invalid_argument("fitSumOfSines: " + std::to_string(x.size()) + " samples for " +
                                    std::to_string(3 * terms) + " parameters");
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw std::invalid_argument("fitSumOfSines: non-finite value at sample " + std::to_string(i));

    // Start from the linear Fourier fit in phase x / period: a cos + b sin = R sin(w x + atan2(a, b)).
    std::vector<double> phase;
    for (double xi : x) phase.push_back(xi / period);
    const FourierSeries f = fitFourier(phase, y, terms - 1);
    Eigen::VectorXd p(3 * terms);
    for (int k = 1; k < terms; ++k) {
        const double a = f.a[k - 1], b = f.b[k - 1];
        p.segment<3>(3 * (k - 1)) << std::hypot(a, b), kTwoPi * k / period, std::atan2(a, b);
    }
    p.segment<3>(3 * (terms - 1)) << f.a0, 0.0, kHalfPi;  // a0 sin(0 x + pi/2) = a0
    if (start && static_cast<int>(start->terms.size()) == terms)
        for (int k = 0; k < terms; ++k) p.segment<3>(3 * k) << start->terms[k].amp, start->terms[k].freq, start->terms[k].phase;

    SinesResidual fn{x, y, terms};
    Eigen::LevenbergMarquardt<SinesResidual> lm(fn);
    lm.parameters.maxfev = 2000 * (3 * terms + 1);
    lm.parameters.xtol = 1e-12;
    lm.parameters.ftol = 1e-12;
    const int status = static_cast<int>(lm.minimize(p));

    Eigen::VectorXd r(fn.values());
    fn(p, r);
    SumOfSinesFit out;
    out.series = unpack(p, terms);
    out.rms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
    out.evaluations = static_cast<int>(lm.nfev);
    out.status = status;
    return out;
}

}  // namespace mrknee::gaits
