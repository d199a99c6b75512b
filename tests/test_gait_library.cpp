// Tests of the gait library beyond Camargo: every built-in against its source CSV, the Schwartz and
// Embry metadata, and the speed / incline interpolation gaitFor().
#include "gaits/gaits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "csv_column.h"

namespace g = mrknee::gaits;
namespace fs = std::filesystem;
using mrknee::testing::csvColumn;

namespace {

const fs::path kDataDir = MRKNEE_GAIT_DATA_DIR;

struct Source {
    fs::path csv;
    std::string thighCol;
};

// Where each built-in came from (mirrors gaits/tools/fit_builtin_gaits.cpp, written out here so
// a renaming on either side shows up).
Source sourceOf(const std::string& name) {
    if (name.rfind("camargo2021-stair-", 0) == 0)
        return {kDataDir / "camargo2021_stairs" / ("camargo2021_stair_" + name.substr(18) + ".csv"), "thigh_sagittal_deg"};
    if (name.rfind("camargo2021-", 0) == 0)
        return {kDataDir / "camargo2021_AB_levelground" / ("camargo2021_levelground_" + name.substr(12) + ".csv"),
                "thigh_sagittal_deg"};
    if (name.rfind("schwartz2008-", 0) == 0) {
        std::string group = name.substr(13);
        std::replace(group.begin(), group.end(), '-', '_');
        return {kDataDir / "schwartz2008_speeds" / ("schwartz2008_" + group + ".csv"), "thigh_sagittal_deg_derived"};
    }
    if (name.rfind("embry2018-", 0) == 0) {
        std::string rest = name.substr(10);  // e.g. p5deg-sl1p33
        rest.replace(rest.find('-'), 1, "_");
        return {kDataDir / "embry2018_incline_model" / ("embry2018model_incline_" + rest + ".csv"), "thigh_sagittal_deg"};
    }
    throw std::runtime_error("no source for " + name);
}

double rmsError(const g::FourierSeries& s, const std::vector<double>& pct, const std::vector<double>& y) {
    double e = 0;
    for (std::size_t i = 0; i < pct.size(); ++i) e += std::pow(s.value(pct[i] / 100) - y[i], 2);
    return std::sqrt(e / static_cast<double>(pct.size()));
}

void expectSameSeries(const g::FourierSeries& a, const g::FourierSeries& b, double tol, const std::string& what) {
    EXPECT_NEAR(a.a0, b.a0, tol) << what;
    ASSERT_EQ(a.harmonics(), b.harmonics()) << what;
    for (int k = 0; k < a.harmonics(); ++k) {
        EXPECT_NEAR(a.a[k], b.a[k], tol) << what << " a" << k + 1;
        EXPECT_NEAR(a.b[k], b.b[k], tol) << what << " b" << k + 1;
    }
}

g::FourierSeries difference(const g::FourierSeries& a, const g::FourierSeries& b) {
    g::FourierSeries d{a.a0 - b.a0, {}, {}};
    for (int k = 0; k < a.harmonics(); ++k) {
        d.a.push_back(a.a[k] - b.a[k]);
        d.b.push_back(a.b[k] - b.b[k]);
    }
    return d;
}

}  // namespace

TEST(GaitsLibrary, EveryBuiltinReproducesItsCsv) {
    if (!fs::exists(kDataDir)) GTEST_SKIP() << "gait data not found at " << kDataDir;
    for (const g::GaitCurves& c : g::builtinGaits()) {
        const Source src = sourceOf(c.name);
        ASSERT_TRUE(fs::exists(src.csv)) << src.csv;
        const std::vector<double> pct = csvColumn(src.csv, "gait_percent");
        EXPECT_LT(rmsError(c.thigh_deg, pct, csvColumn(src.csv, src.thighCol)), 0.5) << c.name << " thigh RMS, deg";
        EXPECT_LT(rmsError(c.knee_deg, pct, csvColumn(src.csv, "knee_flexion_deg")), 0.5) << c.name << " knee RMS, deg";
    }
}

TEST(GaitsLibrary, SchwartzMetadata) {
    const std::vector<std::string> groups = {"very-slow", "slow", "free", "fast", "very-fast"};
    double lastSpeed = 0, lastStride = 1e9;
    for (const auto& grp : groups) {
        const g::GaitCurves& c = g::builtinGait("schwartz2008-" + grp);
        EXPECT_NE(c.description.find("CHILDREN"), std::string::npos);
        EXPECT_NE(c.description.find("DIMENSIONLESS"), std::string::npos);
        EXPECT_NE(c.citation.find("doi:10.1016/j.jbiomech.2008.03.034"), std::string::npos);
        EXPECT_NE(c.licence.find("CC BY-SA 4.0"), std::string::npos);
        EXPECT_EQ(c.incline_deg, 0.0);
        EXPECT_GT(c.speed_mps, lastSpeed);  // groups in order of speed, cadence rising
        EXPECT_LT(c.stride_time_s, lastStride);
        lastSpeed = c.speed_mps, lastStride = c.stride_time_s;
    }
    // README.txt, L = 0.90 m: free 1.28 m/s, 112 steps/min; very slow 0.51 m/s, 67 steps/min.
    EXPECT_NEAR(g::builtinGait("schwartz2008-free").speed_mps, 1.28, 0.005);
    EXPECT_NEAR(g::builtinGait("schwartz2008-free").stride_time_s, 120.0 / 112, 0.005);
    EXPECT_NEAR(g::builtinGait("schwartz2008-very-slow").speed_mps, 0.51, 0.005);
    EXPECT_NEAR(g::builtinGait("schwartz2008-very-slow").stride_time_s, 120.0 / 67, 0.01);
    // README.txt sanity: free knee peak swing 59.1 deg at 72 %.
    double peak = -1e9;
    for (int i = 0; i <= 1000; ++i) peak = std::max(peak, g::builtinGait("schwartz2008-free").knee_deg.value(i / 1e3));
    EXPECT_NEAR(peak, 59.1, 0.5);
}

TEST(GaitsLibrary, EmbryMetadata) {
    const std::pair<const char*, double> inclines[] = {{"m10deg", -10}, {"m5deg", -5}, {"m2p5deg", -2.5}, {"p0deg", 0},
                                                       {"p2p5deg", 2.5}, {"p5deg", 5},  {"p10deg", 10}};
    for (const auto& [tag, deg] : inclines) {
        const g::GaitCurves& c = g::builtinGait("embry2018-" + std::string(tag) + "-sl1p33");
        EXPECT_EQ(c.incline_deg, deg);
        EXPECT_NE(c.description.find("MODEL-DERIVED"), std::string::npos);
        EXPECT_NE(c.licence.find("NO licence"), std::string::npos);
        EXPECT_NE(c.citation.find("doi:10.21227/gk32-e868"), std::string::npos);
        EXPECT_DOUBLE_EQ(c.speed_mps, 1.0);
    }
    // README.txt: s = 1.16 / 1.33 / 1.48 ~ 0.8 / 1.0 / 1.2 m/s, stride times ~1.25 / 1.14 / 1.06 s.
    EXPECT_NEAR(g::builtinGait("embry2018-p0deg-sl1p16").stride_time_s, 1.25, 0.01);
    EXPECT_NEAR(g::builtinGait("embry2018-p0deg-sl1p33").stride_time_s, 1.14, 0.01);
    EXPECT_NEAR(g::builtinGait("embry2018-p0deg-sl1p48").stride_time_s, 1.06, 0.01);
    EXPECT_DOUBLE_EQ(g::builtinGait("embry2018-p0deg-sl1p16").speed_mps, 0.8);
    // README.txt sanity: +10 deg thigh 43.4 and knee 38.4 at heel strike.
    EXPECT_NEAR(g::builtinGait("embry2018-p10deg-sl1p33").thigh_deg.value(0), 43.4, 0.2);
    EXPECT_NEAR(g::builtinGait("embry2018-p10deg-sl1p33").knee_deg.value(0), 38.4, 0.2);
}

TEST(GaitsFor, ReproducesMeasuredConditions) {
    for (const char* n : {"camargo2021-slow", "camargo2021-normal", "camargo2021-fast"}) {
        const g::GaitCurves& m = g::builtinGait(n);
        std::string warn = "stale";
        const g::GaitCurves c = g::gaitFor(m.speed_mps, 0.0, false, &warn);
        EXPECT_TRUE(warn.empty()) << warn;
        expectSameSeries(c.thigh_deg, m.thigh_deg, 1e-12, n);
        expectSameSeries(c.knee_deg, m.knee_deg, 1e-12, n);
        EXPECT_NEAR(c.stride_time_s, m.stride_time_s, 1e-12) << n;
        EXPECT_EQ(c.speed_mps, m.speed_mps);
        EXPECT_EQ(c.incline_deg, 0.0);
    }
    // At a measured incline the change from level is that Embry curve minus Embry level.
    const double v = g::builtinGait("camargo2021-normal").speed_mps;
    const g::GaitCurves level = g::gaitFor(v, 0.0);
    const g::GaitCurves& e0 = g::builtinGait("embry2018-p0deg-sl1p33");
    for (const char* n : {"embry2018-m10deg-sl1p33", "embry2018-m2p5deg-sl1p33", "embry2018-p5deg-sl1p33",
                          "embry2018-p10deg-sl1p33"}) {
        const g::GaitCurves& e = g::builtinGait(n);
        const g::GaitCurves c = g::gaitFor(v, e.incline_deg);
        expectSameSeries(difference(c.thigh_deg, level.thigh_deg), difference(e.thigh_deg, e0.thigh_deg), 1e-12, n);
        expectSameSeries(difference(c.knee_deg, level.knee_deg), difference(e.knee_deg, e0.knee_deg), 1e-12, n);
        EXPECT_EQ(c.stride_time_s, level.stride_time_s);  // incline does not change the cycle time
        EXPECT_EQ(c.incline_deg, e.incline_deg);
        EXPECT_NE(c.licence.find("NO licence"), std::string::npos);  // the Embry caveat travels with it
    }
}

// Linear interpolation of coefficients makes each sample the same convex combination of the two
// neighbours' samples, so it lies between them up to rounding: 1e-9 deg bounds the rounding of
// 17-term sums of ~50-deg terms (~1e-13) with a wide margin, and is far below any physical effect.
TEST(GaitsFor, BetweenConditionsLiesBetween) {
    const double tol = 1e-9;
    const g::GaitCurves &slow = g::builtinGait("camargo2021-slow"), &normal = g::builtinGait("camargo2021-normal"),
                       &fast = g::builtinGait("camargo2021-fast");
    const std::pair<const g::GaitCurves*, const g::GaitCurves*> pairs[] = {{&slow, &normal}, {&normal, &fast}};
    for (const auto& [a, b] : pairs)
        for (double w : {0.1, 0.5, 0.83}) {
            const double v = (1 - w) * a->speed_mps + w * b->speed_mps;
            const g::GaitCurves c = g::gaitFor(v);
            EXPECT_GT(c.stride_time_s, std::min(a->stride_time_s, b->stride_time_s));
            EXPECT_LT(c.stride_time_s, std::max(a->stride_time_s, b->stride_time_s));
            for (int i = 0; i <= 1000; ++i) {
                const double p = i / 1000.0;
                for (auto s : {&g::GaitCurves::thigh_deg, &g::GaitCurves::knee_deg}) {
                    const double y = (c.*s).value(p), ya = (a->*s).value(p), yb = (b->*s).value(p);
                    EXPECT_GE(y, std::min(ya, yb) - tol) << v << " m/s, p " << p;
                    EXPECT_LE(y, std::max(ya, yb) + tol) << v << " m/s, p " << p;
                }
            }
        }
    // Between inclines 2.5 and 5 deg at the normal speed.
    const double v = normal.speed_mps;
    const g::GaitCurves lo = g::gaitFor(v, 2.5), hi = g::gaitFor(v, 5.0), mid = g::gaitFor(v, 3.7);
    for (int i = 0; i <= 1000; ++i) {
        const double p = i / 1000.0;
        for (auto s : {&g::GaitCurves::thigh_deg, &g::GaitCurves::knee_deg}) {
            const double y = (mid.*s).value(p), ya = (lo.*s).value(p), yb = (hi.*s).value(p);
            EXPECT_GE(y, std::min(ya, yb) - tol) << "p " << p;
            EXPECT_LE(y, std::max(ya, yb) + tol) << "p " << p;
        }
    }
    // Cadence, not stride time, is linear in speed: the stride at the midpoint speed is 1 / mean cadence.
    const g::GaitCurves half = g::gaitFor(0.5 * (slow.speed_mps + normal.speed_mps));
    EXPECT_NEAR(half.stride_time_s, 2.0 / (1 / slow.stride_time_s + 1 / normal.stride_time_s), 1e-12);
}

TEST(GaitsFor, OutOfRangeThrowsOrClampsWithWarning) {
    const g::GaitForRange r = g::gaitForRange();
    EXPECT_NEAR(r.speed_min_mps, 0.862, 0.001);
    EXPECT_NEAR(r.speed_max_mps, 1.792, 0.001);
    EXPECT_EQ(r.incline_min_deg, -10.0);
    EXPECT_EQ(r.incline_max_deg, 10.0);
    const std::vector<std::pair<double, double>> outside = {{0.5, 0.0}, {2.2, 0.0}, {1.0, 12.0}, {1.0, -10.5}};
    for (const auto& [v, inc] : outside) {
        try {
            g::gaitFor(v, inc);
            FAIL() << "expected std::invalid_argument for " << v << " m/s, " << inc << " deg";
        } catch (const std::invalid_argument& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(inc == 0.0 ? "0.862 .. 1.792 m/s" : "-10.000 .. 10.000 deg"), std::string::npos) << m;
        }
    }
    std::string warn;
    const g::GaitCurves fast = g::gaitFor(2.2, 12.0, true, &warn);
    EXPECT_NE(warn.find("speed"), std::string::npos) << warn;
    EXPECT_NE(warn.find("incline"), std::string::npos) << warn;
    EXPECT_NE(fast.description.find("clamped"), std::string::npos);
    EXPECT_EQ(fast.speed_mps, r.speed_max_mps);
    EXPECT_EQ(fast.incline_deg, 10.0);
    const g::GaitCurves edge = g::gaitFor(r.speed_max_mps, 10.0);
    expectSameSeries(fast.knee_deg, edge.knee_deg, 0.0, "clamped = edge");
    EXPECT_EQ(fast.stride_time_s, edge.stride_time_s);
    EXPECT_NO_THROW(g::gaitFor(0.1, 0.0, true));  // no warning pointer: fine
    g::gaitFor(1.2, 1.0, true, &warn);
    EXPECT_TRUE(warn.empty()) << "in range: the warning is cleared";
    EXPECT_THROW(g::gaitFor(NAN, 0.0, true), std::invalid_argument);
    EXPECT_THROW(g::gaitFor(1.0, INFINITY, true), std::invalid_argument);
    // And the result plays: the cycle time is a valid GaitReference period.
    EXPECT_NO_THROW(g::GaitReference(g::gaitFor(1.3, -4.0), g::gaitFor(1.3, -4.0).stride_time_s));
}
