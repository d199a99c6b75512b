#include "gaits/fourier.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>
#include <string>

namespace mrknee::gaits {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
}

FourierSeries::Eval FourierSeries::eval(double p) const {
    Eval e{a0, 0.0, 0.0};
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double w = kTwoPi * static_cast<double>(i + 1);  // d/dp of the argument
        const double c = std::cos(w * p), s = std::sin(w * p);
        e.value += a[i] * c + b[i] * s;
        e.d1 += w * (b[i] * c - a[i] * s);
        e.d2 -= w * w * (a[i] * c + b[i] * s);
    }
    return e;
}

FourierSeries fitFourier(const std::vector<double>& phase, const std::vector<double>& y, int harmonics) {
    if (harmonics < 0)
        throw std::invalid_argument("fitFourier: harmonics must be >= 0, got " + std::to_string(harmonics));
    if (phase.size() != y.size())
        throw std::invalid_argument("fitFourier: phase has " + std::to_string(phase.size()) +
                                    " samples but y has " + std::to_string(y.size()));
    const std::size_t unknowns = 2 * static_cast<std::size_t>(harmonics) + 1;
    if (phase.size() < unknowns)
        throw std::invalid_argument("fitFourier: " + std::to_string(phase.size()) + " samples for " +
                                    std::to_string(harmonics) + " harmonics; need at least 2N+1 = " +
                                    std::to_string(unknowns));
    for (std::size_t i = 0; i < phase.size(); ++i)
        if (!std::isfinite(phase[i]) || !std::isfinite(y[i]))
            throw std::invalid_argument("fitFourier: non-finite value at sample " + std::to_string(i));

    // Columns: 1, cos(2 pi k p), sin(2 pi k p) for k = 1..N.
    const Eigen::Index n = static_cast<Eigen::Index>(phase.size());
    Eigen::MatrixXd A(n, static_cast<Eigen::Index>(unknowns));
    Eigen::VectorXd rhs(n);
    for (Eigen::Index r = 0; r < n; ++r) {
        const double p = phase[static_cast<std::size_t>(r)];
        A(r, 0) = 1.0;
        for (int k = 1; k <= harmonics; ++k) {
            A(r, 2 * k - 1) = std::cos(kTwoPi * k * p);
            A(r, 2 * k) = std::sin(kTwoPi * k * p);
        }
        rhs(r) = y[static_cast<std::size_t>(r)];
    }
    // Column-pivoting QR: well conditioned for this basis and reports rank, so repeated or
    // aliased phases (e.g. all samples at the same p) are caught instead of giving garbage.
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    if (qr.rank() < A.cols())
        throw std::invalid_argument("fitFourier: the sample phases do not determine " +
                                    std::to_string(harmonics) + " harmonics (rank " +
                                    std::to_string(qr.rank()) + " < " + std::to_string(unknowns) + ")");
    const Eigen::VectorXd x = qr.solve(rhs);

    FourierSeries s;
    s.a0 = x(0);
    for (int k = 1; k <= harmonics; ++k) {
        s.a.push_back(x(2 * k - 1));
        s.b.push_back(x(2 * k));
    }
    return s;
}

}  // namespace mrknee::gaits
