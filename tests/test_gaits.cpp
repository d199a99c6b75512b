// Tests of mrknee::gaits: Fourier fit and derivatives, GaitReference timing, built-in gaits vs data.
#include "gaits/gaits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace g = mrknee::gaits;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Bound on |d^m y / dp^m| over all p: sum_k (2 pi k)^m (|a_k| + |b_k|) (plus |a0| for m = 0).
double derivBound(const g::FourierSeries& s, int m) {
    double b = m == 0 ? std::abs(s.a0) : 0.0;
    for (int k = 1; k <= s.harmonics(); ++k)
        b += std::pow(2 * kPi * k, m) * (std::abs(s.a[k - 1]) + std::abs(s.b[k - 1]));
    return b;
}

// Tolerances of central differences with step h (Taylor remainder plus rounding, with a
// factor 10 of margin): first derivative h^2/6 |y'''| + eps |y|/h, second h^2/12 |y''''| + 4 eps |y|/h^2.
double tolD1(const g::FourierSeries& s, double h) {
    return 10 * (h * h / 6 * derivBound(s, 3) + kEps * derivBound(s, 0) / h);
}
double tolD2(const g::FourierSeries& s, double h) {
    return 10 * (h * h / 12 * derivBound(s, 4) + 4 * kEps * derivBound(s, 0) / (h * h));
}

g::FourierSeries synthetic() { return g::FourierSeries{1.5, {2.0, -0.7, 0.3}, {-1.1, 0.4, 0.05}}; }

// The test's own small CSV reader: header row of names, numeric rows; columns by name.
struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::vector<double> col(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) throw std::runtime_error("no column " + name);
        std::vector<double> v;
        for (const auto& r : rows) v.push_back(r.at(static_cast<std::size_t>(it - header.begin())));
        return v;
    }
};

std::vector<std::string> cells(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    return out;
}

Table readTable(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    Table t;
    std::string line;
    std::getline(in, line);
    t.header = cells(line);
    while (std::getline(in, line)) {
        if (cells(line).empty()) continue;
        std::vector<double> r;
        for (const auto& c : cells(line)) r.push_back(std::stod(c));
        t.rows.push_back(r);
    }
    return t;
}

const std::filesystem::path kCamargoDir = std::filesystem::path(MRKNEE_GAIT_DATA_DIR) / "camargo2021_AB_levelground";

}  // namespace

TEST(GaitsFourier, FitRecoversKnownCoefficients) {
    const g::FourierSeries truth = synthetic();
    std::vector<double> p, y;
    for (int i = 0; i < 37; ++i) {  // irregular phases, some outside [0, 1): periodicity is assumed
        p.push_back(-0.4 + 0.0391 * i + 0.003 * std::sin(7.0 * i));
        y.push_back(truth.value(p.back()));
    }
    const g::FourierSeries fit = g::fitFourier(p, y, 3);
    ASSERT_EQ(fit.harmonics(), 3);
    EXPECT_NEAR(fit.a0, truth.a0, 1e-10);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(fit.a[k], truth.a[k], 1e-10) << "a" << k + 1;
        EXPECT_NEAR(fit.b[k], truth.b[k], 1e-10) << "b" << k + 1;
    }
    // More harmonics than the truth has: the extra ones come out zero.
    const g::FourierSeries over = g::fitFourier(p, y, 5);
    EXPECT_NEAR(over.a[4], 0.0, 1e-10);
    EXPECT_NEAR(over.b[4], 0.0, 1e-10);
}

TEST(GaitsFourier, DerivativesMatchFiniteDifferences) {
    const g::FourierSeries s = synthetic();
    // h = 1e-3 balances truncation (~h^2 |y'''|) against rounding (~eps/h) for d1, and keeps the
    // rounding of the second difference (~eps/h^2 = 2e-10) far below its truncation (~h^2 |y''''|).
    const double h = 1e-3;
    for (double p = -0.5; p <= 1.5; p += 0.037) {
        const double fd1 = (s.value(p + h) - s.value(p - h)) / (2 * h);
        const double fd2 = (s.value(p + h) - 2 * s.value(p) + s.value(p - h)) / (h * h);
        EXPECT_NEAR(s.d1(p), fd1, tolD1(s, h)) << "p=" << p;
        EXPECT_NEAR(s.d2(p), fd2, tolD2(s, h)) << "p=" << p;
        const g::FourierSeries::Eval e = s.eval(p);
        EXPECT_DOUBLE_EQ(e.value, s.value(p));
    }
    EXPECT_LT(tolD1(s, h), 1e-3 * derivBound(s, 1));  // the check is meaningful, not vacuous
    EXPECT_LT(tolD2(s, h), 1e-3 * derivBound(s, 2));
}

TEST(GaitsFourier, BadInputThrows) {
    const std::vector<double> p = {0.0, 0.2, 0.4, 0.6, 0.8}, y = {1, 2, 3, 2, 1};
    EXPECT_THROW(g::fitFourier(p, {1, 2, 3}, 1), std::invalid_argument);  // size mismatch
    EXPECT_THROW(g::fitFourier(p, y, 3), std::invalid_argument);          // 5 samples < 7 unknowns
    EXPECT_THROW(g::fitFourier(p, y, -1), std::invalid_argument);
    EXPECT_THROW(g::fitFourier({0.0, 0.2, NAN, 0.6, 0.8}, y, 1), std::invalid_argument);
    EXPECT_THROW(g::fitFourier(p, {1, 2, INFINITY, 2, 1}, 1), std::invalid_argument);
    EXPECT_THROW(g::fitFourier({0.1, 0.1, 1.1, 0.1, 2.1}, y, 1), std::invalid_argument);  // one distinct phase
    EXPECT_NO_THROW(g::fitFourier(p, y, 2));                                              // 5 = 2N+1 is enough
}

TEST(GaitsReference, DerivativesMatchFiniteDifferencesInTime) {
    const g::GaitReference ref(g::builtinGait("camargo2021-normal"), 1.3);
    const double T = ref.cycleTime(), h = 1e-4;
    // Time-domain bounds: phase bounds scaled by T^-m, degrees to radians.
    const double r = kPi / 180;
    const auto& c = ref.curves();
    const double tolThD1 = r * tolD1(c.thigh_deg, h / T) / T, tolThD2 = r * tolD2(c.thigh_deg, h / T) / (T * T);
    const double tolKnD1 = r * tolD1(c.knee_deg, h / T) / T, tolKnD2 = r * tolD2(c.knee_deg, h / T) / (T * T);
    for (double t = -1.0; t < 3.0; t += 0.0173) {
        const g::JointReference m = ref.at(t - h), z = ref.at(t), pl = ref.at(t + h);
        EXPECT_NEAR(z.thigh_d, (pl.thigh - m.thigh) / (2 * h), tolThD1) << "t=" << t;
        EXPECT_NEAR(z.knee_d, (pl.knee - m.knee) / (2 * h), tolKnD1) << "t=" << t;
        EXPECT_NEAR(z.thigh_dd, (pl.thigh - 2 * z.thigh + m.thigh) / (h * h), tolThD2) << "t=" << t;
        EXPECT_NEAR(z.knee_dd, (pl.knee - 2 * z.knee + m.knee) / (h * h), tolKnD2) << "t=" << t;
        EXPECT_DOUBLE_EQ(z.shank(), z.thigh - z.knee);
    }
    EXPECT_LT(tolKnD2, 0.1);  // rad/s^2, against peaks of tens of rad/s^2
}

TEST(GaitsReference, PeriodicAndPhase) {
    const double T = 1.1;
    const g::GaitReference ref(g::builtinGait(), T);
    EXPECT_EQ(ref.curves().name, g::kDefaultGaitName);
    for (double t = -2.3; t < 4.0; t += 0.0791) {
        const g::JointReference a = ref.at(t), b = ref.at(t + T);
        EXPECT_NEAR(a.thigh, b.thigh, 1e-9);
        EXPECT_NEAR(a.thigh_d, b.thigh_d, 1e-8);
        EXPECT_NEAR(a.thigh_dd, b.thigh_dd, 1e-6);
        EXPECT_NEAR(a.knee, b.knee, 1e-9);
        EXPECT_NEAR(a.knee_d, b.knee_d, 1e-8);
        EXPECT_NEAR(a.knee_dd, b.knee_dd, 1e-6);
        EXPECT_GE(ref.phase(t), 0.0);
        EXPECT_LT(ref.phase(t), 1.0);
    }
    EXPECT_NEAR(ref.phase(0.25 * T), 0.25, 1e-12);
    EXPECT_NEAR(ref.phase(-0.25 * T), 0.75, 1e-12);
    EXPECT_NEAR(ref.gaitPercent(3.5 * T), 50.0, 1e-9);
    EXPECT_EQ(ref.phase(-1e-300), 0.0);  // wraps to 1 - tiny, which rounds to 1: must map to 0
    // At t = 0 (heel strike) the angles are the series values at p = 0, in radians.
    EXPECT_NEAR(ref.at(0).knee, ref.curves().knee_deg.value(0) * kPi / 180, 1e-12);
    EXPECT_THROW(g::GaitReference(g::builtinGait(), 0.0), std::invalid_argument);
    EXPECT_THROW(g::GaitReference(g::builtinGait(), -1.0), std::invalid_argument);
    EXPECT_THROW(g::GaitReference(g::builtinGait(), NAN), std::invalid_argument);
}

TEST(GaitsBuiltin, NamesAndLookup) {
    const std::vector<std::string> names = g::builtinGaitNames();
    // Default first, then the rest of Camargo, Schwartz by speed, Embry by incline then stride length, then
    // the Camargo stairs.
    ASSERT_EQ(names, (std::vector<std::string>{
                         "camargo2021-normal", "camargo2021-slow", "camargo2021-fast", "schwartz2008-very-slow",
                         "schwartz2008-slow", "schwartz2008-free", "schwartz2008-fast", "schwartz2008-very-fast",
                         "embry2018-m10deg-sl1p33", "embry2018-m5deg-sl1p33", "embry2018-m2p5deg-sl1p33",
                         "embry2018-p0deg-sl1p33", "embry2018-p2p5deg-sl1p33", "embry2018-p5deg-sl1p33",
                         "embry2018-p10deg-sl1p33", "embry2018-p0deg-sl1p16", "embry2018-p0deg-sl1p48",
                         "camargo2021-stair-ascent", "camargo2021-stair-descent"}));
    const auto list = g::builtinGaits();
    ASSERT_EQ(list.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        const g::GaitCurves& c = g::builtinGait(names[i]);
        EXPECT_EQ(&list[i].get(), &c);  // the listing refers to the table itself
        EXPECT_EQ(c.name, names[i]);
        EXPECT_FALSE(c.source.empty());
        EXPECT_FALSE(c.citation.empty());
        EXPECT_FALSE(c.licence.empty());
        EXPECT_FALSE(c.description.empty());
        EXPECT_EQ(c.thigh_deg.harmonics(), 8) << c.name;
        EXPECT_EQ(c.knee_deg.harmonics(), 8) << c.name;
        EXPECT_GT(c.stride_time_s, 0.7) << c.name;
        EXPECT_LT(c.stride_time_s, 1.9) << c.name;
        const bool stairs = names[i].rfind("camargo2021-stair-", 0) == 0;
        // The stair gaits have no speed (no tread depth in their data): test_stairs_data.cpp.
        if (!stairs) {
            EXPECT_GT(c.speed_mps, 0.5) << c.name;
        }
        if (names[i].rfind("camargo2021-", 0) == 0 && !stairs) {
            EXPECT_NE(c.citation.find("doi:10.1016/j.jbiomech.2021.110320"), std::string::npos);
            EXPECT_NE(c.licence.find("CC BY 4.0"), std::string::npos);
            EXPECT_NE(c.description.find("one subject"), std::string::npos);
            EXPECT_EQ(c.incline_deg, 0.0);
        }
    }
    try {
        g::builtinGait("no-such-gait");
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("camargo2021-fast"), std::string::npos) << e.what();
    }
    // README.txt: normal 1.16 m/s at 105 steps/min (stride = 120/105 s).
    EXPECT_NEAR(g::builtinGait("camargo2021-normal").speed_mps, 1.16, 0.01);
    EXPECT_NEAR(g::builtinGait("camargo2021-normal").stride_time_s, 120.0 / 105.0, 0.01);
}

TEST(GaitsBuiltin, ReproduceCamargoData) {
    if (!std::filesystem::exists(kCamargoDir)) GTEST_SKIP() << "gait data not found at " << kCamargoDir;
    for (const std::string cond : {"normal", "slow", "fast"}) {
        const Table t = readTable(kCamargoDir / ("camargo2021_levelground_" + cond + ".csv"));
        ASSERT_EQ(t.rows.size(), 101u);
        const g::GaitCurves& c = g::builtinGait("camargo2021-" + cond);
        const std::vector<double> pct = t.col("gait_percent"), thigh = t.col("thigh_sagittal_deg"),
                                  knee = t.col("knee_flexion_deg");
        double sTh = 0, sKn = 0;
        for (std::size_t i = 0; i < pct.size(); ++i) {
            sTh += std::pow(c.thigh_deg.value(pct[i] / 100) - thigh[i], 2);
            sKn += std::pow(c.knee_deg.value(pct[i] / 100) - knee[i], 2);
        }
        EXPECT_LT(std::sqrt(sTh / 101), 0.5) << cond << " thigh RMS, deg";
        EXPECT_LT(std::sqrt(sKn / 101), 0.5) << cond << " knee RMS, deg";
    }
    // README.txt: normal knee peak 66.0 deg at 71 %.
    const g::FourierSeries& knee = g::builtinGait("camargo2021-normal").knee_deg;
    double peak = -1e9, at = 0;
    for (int i = 0; i <= 1000; ++i)
        if (knee.value(i / 1000.0) > peak) peak = knee.value(i / 1000.0), at = i / 10.0;
    EXPECT_NEAR(peak, 66.0, 0.5);
    EXPECT_NEAR(at, 71.0, 1.5);
}
