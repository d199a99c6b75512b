#include "gaits/gait_for.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace mrknee::gaits {

namespace {

// Anchors by name in the built-in table, so they follow any regeneration of the coefficients.
const char* const kSpeedAnchors[] = {"camargo2021-slow", "camargo2021-normal", "camargo2021-fast"};
const char* const kInclineAnchors[] = {"embry2018-m10deg-sl1p33", "embry2018-m5deg-sl1p33",
                                       "embry2018-m2p5deg-sl1p33", "embry2018-p0deg-sl1p33",
                                       "embry2018-p2p5deg-sl1p33", "embry2018-p5deg-sl1p33",
                                       "embry2018-p10deg-sl1p33"};
const char* const kInclineLevel = "embry2018-p0deg-sl1p33";

std::string fmt(const char* f, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

double coef(const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : 0.0; }

// (1 - w) x + w y, coefficient by coefficient, shorter series padded with zeros. Written as this
// convex combination (not x + w (y - x)) so that w = 0 and w = 1 return x and y exactly.
FourierSeries lerp(const FourierSeries& x, const FourierSeries& y, double w) {
    FourierSeries s;
    s.a0 = (1 - w) * x.a0 + w * y.a0;
    const std::size_t n = std::max(x.a.size(), y.a.size());
    for (std::size_t i = 0; i < n; ++i) {
        s.a.push_back((1 - w) * coef(x.a, i) + w * coef(y.a, i));
        s.b.push_back((1 - w) * coef(x.b, i) + w * coef(y.b, i));
    }
    return s;
}

FourierSeries add(const FourierSeries& x, const FourierSeries& y, double sign) {
    FourierSeries s;
    s.a0 = x.a0 + sign * y.a0;
    const std::size_t n = std::max(x.a.size(), y.a.size());
    for (std::size_t i = 0; i < n; ++i) {
        s.a.push_back(coef(x.a, i) + sign * coef(y.a, i));
        s.b.push_back(coef(x.b, i) + sign * coef(y.b, i));
    }
    return s;
}

// Index i and weight w of x in the sorted knots: x = (1 - w) k[i] + w k[i + 1], x within [k0, kn].
std::pair<std::size_t, double> bracket(const std::vector<double>& k, double x) {
    std::size_t i = 0;
    while (i + 2 < k.size() && x > k[i + 1]) ++i;
    return {i, (x - k[i]) / (k[i + 1] - k[i])};
}

double clampTo(double x, double lo, double hi, const char* what, const char* unit, const char* source,
               bool extrapolate, std::string& warn) {
    if (x >= lo && x <= hi) return x;
    const std::string range = std::string(what) + " " + fmt("%g", x) + " " + unit + " is outside the data range " +
                              fmt("%.3f", lo) + " .. " + fmt("%.3f", hi) + " " + unit + " (" + source + ")";
    // No function name and no option: the caller's message names its key (biomech/scenario.cpp) or option.
    if (!extrapolate) throw std::invalid_argument(range + "; extrapolating clamps it to the range");
    const double c = std::clamp(x, lo, hi);
    warn += (warn.empty() ? "" : "; ") + range + ": clamped to " + fmt("%.3f", c) + " " + unit;
    return c;
}

}  // namespace

GaitForRange gaitForRange() {
    return {builtinGait(kSpeedAnchors[0]).speed_mps, builtinGait(kSpeedAnchors[2]).speed_mps,
            builtinGait(kInclineAnchors[0]).incline_deg, builtinGait(kInclineAnchors[6]).incline_deg};
}

GaitCurves gaitFor(double speed_mps, double incline_deg, bool extrapolate, std::string* warning) {
    if (!std::isfinite(speed_mps) || !std::isfinite(incline_deg))
        throw std::invalid_argument("the speed and the incline must be finite numbers");
    const GaitForRange r = gaitForRange();
    std::string warn;
    const double v = clampTo(speed_mps, r.speed_min_mps, r.speed_max_mps, "speed", "m/s",
                             "Camargo 2021 adult level-ground trials", extrapolate, warn);
    const double inc = clampTo(incline_deg, r.incline_min_deg, r.incline_max_deg, "incline", "deg",
                               "Embry 2018 model at s = 1.33", extrapolate, warn);
    if (warning) *warning = warn;

    // Speed: coefficients and cadence between the bracketing Camargo trials.
    std::vector<double> speeds;
    for (const char* n : kSpeedAnchors) speeds.push_back(builtinGait(n).speed_mps);
    const auto [i, w] = bracket(speeds, v);
    const GaitCurves& lo = builtinGait(kSpeedAnchors[i]);
    const GaitCurves& hi = builtinGait(kSpeedAnchors[i + 1]);

    GaitCurves g;
    g.thigh_deg = lerp(lo.thigh_deg, hi.thigh_deg, w);
    g.knee_deg = lerp(lo.knee_deg, hi.knee_deg, w);
    const double cadence = (1 - w) / lo.stride_time_s + w / hi.stride_time_s;  // strides per second
    g.stride_time_s = w == 0.0 ? lo.stride_time_s : w == 1.0 ? hi.stride_time_s : 1.0 / cadence;
    g.speed_mps = v;
    g.incline_deg = inc;

    // Incline: Embry offset from its own level curve, added to the speed curve.
    if (inc != 0.0) {
        std::vector<double> incl;
        for (const char* n : kInclineAnchors) incl.push_back(builtinGait(n).incline_deg);
        const auto [j, u] = bracket(incl, inc);
        const GaitCurves& a = builtinGait(kInclineAnchors[j]);
        const GaitCurves& b = builtinGait(kInclineAnchors[j + 1]);
        const GaitCurves& level = builtinGait(kInclineLevel);
        g.thigh_deg = add(g.thigh_deg, add(lerp(a.thigh_deg, b.thigh_deg, u), level.thigh_deg, -1), 1);
        g.knee_deg = add(g.knee_deg, add(lerp(a.knee_deg, b.knee_deg, u), level.knee_deg, -1), 1);
    }

    g.name = "gaitfor-v" + fmt("%.3f", v) + "-i" + fmt("%+.2f", inc);
    g.source = inc == 0.0 ? "Camargo 2021 (interp.)" : "Camargo 2021 + Embry 2018 (interp.)";
    g.description = "Interpolated gait at " + fmt("%.3f", v) + " m/s, incline " + fmt("%+.2f", inc) +
                    " deg: Camargo 2021 Fourier coefficients interpolated linearly in speed between " + lo.name +
                    " and " + hi.name + " (weight " + fmt("%.3f", w) + "), stride time from cadence interpolated " +
                    "linearly in speed" +
                    (inc == 0.0 ? std::string(".")
                                : "; plus the Embry 2018 model's incline offset (curve at the incline minus its level "
                                  "curve, s = 1.33), interpolated linearly in incline. The offset is model-derived "
                                  "and its speed dependence is ignored.") +
                    (warn.empty() ? "" : " Warning: " + warn + ".") + " Caveats as for " + lo.name +
                    ": one adult subject, knee ~5 deg above clinical norms.";
    g.citation = lo.citation + (inc == 0.0 ? "" : " | " + builtinGait(kInclineLevel).citation);
    g.licence = lo.licence + (inc == 0.0 ? "" : " | " + builtinGait(kInclineLevel).licence);
    return g;
}

}  // namespace mrknee::gaits
