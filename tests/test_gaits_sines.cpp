// Tests of the seed's sum-of-sines form: derivatives, Table 2 as printed (and its documented
// mismatch with the seed's stated extremes), and the refit to measured data.
#include "gaits/gaits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace g = mrknee::gaits;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct Extremes {
    double min, minPct, max, maxPct;
};

// Extremes over one cycle t in [0, 1) s, gait percent = 100 t / cycle.
template <class F>
Extremes extremes(const g::SumOfSinesGait& s, F f) {
    Extremes e{1e9, 0, -1e9, 0};
    for (int i = 0; i < 1000; ++i) {
        const double t = s.cycle_s * i / 1000.0, y = (s.*f)(t).value;
        if (y < e.min) e.min = y, e.minPct = i / 10.0;
        if (y > e.max) e.max = y, e.maxPct = i / 10.0;
    }
    return e;
}
}  // namespace

TEST(GaitsSines, DerivativesMatchFiniteDifferences) {
    const g::SumOfSines s{{{3.0, 2.1, 0.4}, {-1.5, 7.3, -1.0}, {0.7, 0.2, 2.0}}};
    // Central differences: d1 with h1 = 1e-5 errs by ~h1^2/6 |y'''| + eps |y| / h1 ~ 1e-8, d2 with
    // h = 1e-4 by ~h^2/12 |y''''| + 4 eps |y| / h^2 ~ 4e-6 (|y'''| <= 600, |y''''| <= 4300 here).
    const double h = 1e-4, h1 = 1e-5;
    for (double x = -2; x < 3; x += 0.173) {
        const auto e = s.eval(x);
        EXPECT_NEAR(e.d1, (s.value(x + h1) - s.value(x - h1)) / (2 * h1), 1e-7) << x;
        EXPECT_NEAR(e.d2, (s.value(x + h) - 2 * s.value(x) + s.value(x - h)) / (h * h), 1e-4) << x;
    }
    // Time derivatives of a gait scale by omega and omega^2; knee = thigh - shank.
    const g::SumOfSinesGait gait = g::zuo2021Table2(g::SeedTimeReading::kOmegaTwoPi);
    for (double t = 0; t < 1; t += 0.09) {
        const auto th = gait.thigh(t), sh = gait.shank(t), kn = gait.knee(t);
        EXPECT_NEAR(th.d1, (gait.thigh(t + h).value - gait.thigh(t - h).value) / (2 * h), 1e-3 * std::abs(th.d1) + 1e-3);
        EXPECT_DOUBLE_EQ(kn.value, th.value - sh.value);
        EXPECT_DOUBLE_EQ(kn.d2, th.d2 - sh.d2);
    }
}

TEST(GaitsSines, Table2AsPrinted) {
    for (auto reading : {g::SeedTimeReading::kOmegaTwoPi, g::SeedTimeReading::kOmegaOne}) {
        const g::SumOfSinesGait s = g::zuo2021Table2(reading);
        EXPECT_EQ(s.name, g::kSeedGaitName);
        ASSERT_EQ(s.theta1_deg.terms.size(), 6u);
        ASSERT_EQ(s.theta2_deg.terms.size(), 6u);
        // Spot checks against the seed's Table 2 (rows 1, 4, 6).
        EXPECT_EQ(s.theta1_deg.terms[0].amp, 9.169);
        EXPECT_EQ(s.theta1_deg.terms[3].phase, 9.817);
        EXPECT_EQ(s.theta1_deg.terms[5].freq, 1.89);
        EXPECT_EQ(s.theta2_deg.terms[3].freq, -6.663);
        EXPECT_EQ(s.theta2_deg.terms[4].freq, 0.2002);
        EXPECT_EQ(s.theta2_deg.terms[5].amp, 27.25);
        EXPECT_EQ(s.cycle_s, 1.0);
    }
    EXPECT_DOUBLE_EQ(g::zuo2021Table2(g::SeedTimeReading::kOmegaTwoPi).omega, 2 * kPi);
    EXPECT_DOUBLE_EQ(g::zuo2021Table2(g::SeedTimeReading::kOmegaOne).omega, 1.0);
}

// The seed states theta1 from -19.1 deg at 52 % to 24.7 deg at 0 %, theta2 from -61.4 deg at 67 % to
// 21.5 deg at 0 %. Table 2 as printed misses them under both readings of w t (design/MODEL.md). This
// test records that: if Table 2 were "fixed" to match, it would fail and should then be revisited.
TEST(GaitsSines, Table2MissesTheStatedExtremes) {
    for (auto reading : {g::SeedTimeReading::kOmegaTwoPi, g::SeedTimeReading::kOmegaOne}) {
        const g::SumOfSinesGait s = g::zuo2021Table2(reading);
        const Extremes t1 = extremes(s, &g::SumOfSinesGait::thigh), t2 = extremes(s, &g::SumOfSinesGait::shank);
        const double misses[] = {
            std::abs(t1.min - -19.1), std::abs(t1.max - 24.7), std::abs(s.thigh(0.52).value - -19.1),
            std::abs(s.thigh(0.0).value - 24.7), std::abs(t2.min - -61.4), std::abs(t2.max - 21.5),
            std::abs(s.shank(0.67).value - -61.4), std::abs(s.shank(0.0).value - 21.5)};
        const double worst = *std::max_element(std::begin(misses), std::end(misses));
        EXPECT_GT(worst, 5.0) << "reading " << static_cast<int>(reading) << ": Table 2 now matches the stated "
                              << "extremes; update design/MODEL.md and this test";
        RecordProperty(reading == g::SeedTimeReading::kOmegaTwoPi ? "worst_miss_deg_2pi" : "worst_miss_deg_1",
                       std::to_string(worst));
        std::printf("[ seed ] reading %s: theta1 %.1f @%.0f%% .. %.1f @%.0f%% (stated -19.1 @52 .. 24.7 @0), "
                    "theta2 %.1f @%.0f%% .. %.1f @%.0f%% (stated -61.4 @67 .. 21.5 @0); worst miss %.1f deg\n",
                    reading == g::SeedTimeReading::kOmegaTwoPi ? "w=2pi" : "w=1", t1.min, t1.minPct, t1.max,
                    t1.maxPct, t2.min, t2.minPct, t2.max, t2.maxPct, worst);
    }
    // The projection onto a FourierSeries plays in a GaitReference (for `gait show`), caveat attached.
    const g::GaitCurves c = g::zuo2021Table2().toGaitCurves();
    EXPECT_EQ(c.name, "zuo2021-table2");
    EXPECT_NE(c.description.find("NOT reproduce"), std::string::npos);
    EXPECT_NO_THROW(g::GaitReference(c, c.stride_time_s));
}

TEST(GaitsSines, FitRecoversAKnownSum) {
    // Harmonic frequencies and an offset: exactly representable by the fit's starting form.
    const g::SumOfSines truth{{{12.0, 2 * kPi, 0.3}, {-5.0, 4 * kPi, 1.1}, {2.0, 6 * kPi, -0.4}}};
    std::vector<double> x, y;
    for (int i = 0; i < 80; ++i) x.push_back(i / 80.0), y.push_back(20.0 + truth.value(x.back()));
    const g::SumOfSinesFit f = g::fitSumOfSines(x, y, 4);
    EXPECT_LT(f.rms, 1e-8);
    EXPECT_EQ(f.series.terms.size(), 4u);
    EXPECT_THROW(g::fitSumOfSines(x, y, 0), std::invalid_argument);
    EXPECT_THROW(g::fitSumOfSines({0.0, 0.5}, {1.0, 2.0}, 6), std::invalid_argument);
    EXPECT_THROW(g::fitSumOfSines(x, std::vector<double>(x.size(), NAN), 6), std::invalid_argument);
}

TEST(GaitsSines, RefitToCamargoNormalKnee) {
    const std::filesystem::path csv = std::filesystem::path(MRKNEE_GAIT_DATA_DIR) / "camargo2021_AB_levelground" /
                                      "camargo2021_levelground_normal.csv";
    if (!std::filesystem::exists(csv)) GTEST_SKIP() << "gait data not found at " << csv;
    // Columns gait_percent (0) and knee_flexion_deg (3) of the shared CSV.
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    std::vector<double> t, knee;
    const double T = g::builtinGait("camargo2021-normal").stride_time_s;
    while (std::getline(in, line)) {
        std::vector<double> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(std::stod(c));
        if (cells.size() < 4) continue;
        t.push_back(cells[0] / 100 * T);  // time in s, as eq. (1)-(2) with w = 1 rad/s
        knee.push_back(cells[3]);
    }
    ASSERT_EQ(t.size(), 101u);
    const g::SumOfSinesFit f = g::fitSumOfSines(t, knee, 6, T);
    EXPECT_LT(f.rms, 1.0) << "deg";
    std::printf("[ seed ] six-sine refit of Camargo normal knee: RMS %.3f deg after %d evaluations (status %d)\n",
                f.rms, f.evaluations, f.status);
    // The refit evaluates like the data at the peak (README: 66.0 deg at 71 %).
    EXPECT_NEAR(f.series.value(0.71 * T), 66.0, 1.5);
}
