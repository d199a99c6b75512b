// The seed's Table 2 (seeds/000_30af3f0671c34fc6.txt, eq. 1-2) as printed, as a gait source.
#include "gaits/sum_of_sines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace mrknee::gaits {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;

std::string fmt(const char* f, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}
}  // namespace

FourierSeries::Eval SumOfSinesGait::thigh(double t) const {
    const FourierSeries::Eval e = theta1_deg.eval(omega * t);
    return {e.value, e.d1 * omega, e.d2 * omega * omega};
}

FourierSeries::Eval SumOfSinesGait::shank(double t) const {
    const FourierSeries::Eval e = theta2_deg.eval(omega * t);
    return {e.value, e.d1 * omega, e.d2 * omega * omega};
}

FourierSeries::Eval SumOfSinesGait::knee(double t) const {
    const FourierSeries::Eval a = thigh(t), b = shank(t);
    return {a.value - b.value, a.d1 - b.d1, a.d2 - b.d2};
}

GaitCurves SumOfSinesGait::toGaitCurves(int harmonics) const {
    // 200 samples over [0, 1): well above the 2N+1 unknowns for any sensible N.
    std::vector<double> p, th, kn;
    for (int i = 0; i < 200; ++i) {
        p.push_back(i / 200.0);
        th.push_back(thigh(p.back() * cycle_s).value);
        kn.push_back(knee(p.back() * cycle_s).value);
    }
    GaitCurves c;
    c.name = name;
    c.source = "Zuo 2021 Table 2";
    c.citation = citation;
    c.licence = licence;
    c.stride_time_s = cycle_s;
    c.speed_mps = 0.0;  // not stated by the seed
    c.incline_deg = 0.0;
    c.thigh_deg = fitFourier(p, th, harmonics);
    c.knee_deg = fitFourier(p, kn, harmonics);
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        e = std::max({e, std::abs(c.thigh_deg.value(p[i]) - th[i]), std::abs(c.knee_deg.value(p[i]) - kn[i])});
    c.description = description + " Fourier projection (" + std::to_string(harmonics) +
                    " harmonics) of one cycle; max deviation from the sums " + fmt("%.2f", e) +
                    " deg, mostly at the 0/100 % seam where the sums do not close. Speed not stated (0).";
    return c;
}

SumOfSinesGait zuo2021Table2(SeedTimeReading reading) {
    SumOfSinesGait g;
    g.name = kSeedGaitName;
    g.citation =
        "Zuo et al. (2021), MR prosthetic knee design study (the project seed, seeds/000_30af3f0671c34fc6.txt), "
        "eq. (1)-(2) and Table 2 'Fitting parameters of thigh and calf swing angles'.";
    g.licence = "Coefficients quoted from the seed paper's Table 2 for documentation of its model.";
    // Table 2 as printed: i, a1i, a2i, a3i (theta1, thigh) and b1i, b2i, b3i (theta2, calf).
    g.theta1_deg.terms = {{9.169, 23.88, 0.582}, {9.522, 14.17, 0.041}, {23.54, 37.13, 3.735},
                          {10.37, 3.573, 9.817}, {-13.07, 3.119, 5.362}, {1.833, 1.89, 19.13}};
    g.theta2_deg.terms = {{2.798, 0.495, -2.289}, {12.5, 1.494, 2.525},   {5.175, 2.398, 1.184},
                          {19.38, -6.663, -2.905}, {24.8, 0.2002, -2.367}, {27.25, -6.367, -0.363}};
    g.cycle_s = 1.0;  // "t is the time with a value of 1 s": one cycle taken as t in [0, 1) s
    switch (reading) {
        case SeedTimeReading::kOmegaTwoPi:
            g.omega = kTwoPi;
            g.description = "Seed eq. (1)-(2), Table 2 as printed, read as w = 2 pi rad/s (1 Hz), t in [0, 1) s.";
            break;
        case SeedTimeReading::kOmegaOne:
            g.omega = 1.0;
            g.description = "Seed eq. (1)-(2), Table 2 as printed, read as w = 1 rad/s, t in [0, 1) s.";
            break;
        default:
            throw std::invalid_argument("zuo2021Table2: unknown reading");
    }
    g.description += " Does NOT reproduce the extremes the seed states (theta1 -19.1 deg at 52 % to 24.7 deg at 0 %, "
                     "theta2 -61.4 deg at 67 % to 21.5 deg at 0 %); kept to document the printed table, not to drive "
                     "a simulation. thigh = theta1, knee flexion = theta1 - theta2.";
    return g;
}

}  // namespace mrknee::gaits
