// loadGaitFile: columns to phase and angles, validation, Fourier fit.
#include "gaits/gait_file.h"

#include "base/units.h"
#include "gaits/gait_file_detail.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>

namespace mrknee::gaits {

namespace {

// Fewer than 20 samples cannot resolve a gait cycle's knee swing (~30 % of the cycle) even when they
// exceed the 2N+1 unknowns of a low-order fit.
constexpr std::size_t kMinSamples = 20;

std::string fmt(const char* f, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

void requireIncreasing(const detail::TextTable& t, const std::string& col, const std::vector<double>& v) {
    for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1]))
            throw GaitFileError(t.file, t.row_lines[i], col,
                                "not strictly increasing (" + fmt("%g", v[i]) + " after " + fmt("%g", v[i - 1]) +
                                    " on line " + std::to_string(t.row_lines[i - 1]) + ")");
}

double rms(const FourierSeries& s, const std::vector<double>& p, const std::vector<double>& y) {
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) e += std::pow(s.value(p[i]) - y[i], 2);
    return std::sqrt(e / static_cast<double>(p.size()));
}

// The stride of a time-based recording that holds several: the shortest lag at
// which the knee repeats itself. On a uniform grid (linear between samples), the
// RMS difference d(L) of the knee and the knee L later is small for small L, grows
// as the curve decorrelates and falls back near 0 at each multiple of the stride:
// the first local minimum of d under 10 % of the knee's range, after d has been
// above 30 % of it, is the stride (refined between grid points by a parabola
// through d^2). Lags up to 0.6 of the span: two strides recorded up to just before
// the third heel strike (as simulate's motion.mot ends) span a little under two.
// A simulate run's motion.mot holds sim.cycles strides (issues 13 and 25).
struct Repeat {
    double stride_s = 0;  // 0: the knee does not repeat (one stride)
    int strides = 1;
};
Repeat repeatOf(const std::vector<double>& time, const std::vector<double>& knee) {
    // Eight grid points a sample, 200 to 4000: a stride of a 100 Hz file is resolved
    // to a few ms before the refinement, and a small file costs little.
    const int n = static_cast<int>(std::clamp<std::size_t>(8 * time.size(), 200, 4000));
    const double t0 = time.front(), span = time.back() - t0;
    std::vector<double> u(n + 1);
    for (int i = 0, j = 0; i <= n; ++i) {
        const double t = t0 + span * i / n;
        while (j + 2 < static_cast<int>(time.size()) && time[j + 1] < t) ++j;
        const double w = std::clamp((t - time[j]) / (time[j + 1] - time[j]), 0.0, 1.0);
        u[i] = knee[j] + w * (knee[j + 1] - knee[j]);
    }
    const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
    const double range = *hi - *lo;
    if (!(range > 0)) return {};
    const int max_lag = 3 * n / 5;
    std::vector<double> d(max_lag + 2, 0.0);
    for (int lag = 1; lag <= max_lag + 1; ++lag) {
        double e = 0;
        for (int i = 0; i + lag <= n; ++i) e += (u[i + lag] - u[i]) * (u[i + lag] - u[i]);
        d[lag] = std::sqrt(e / (n + 1 - lag));
    }
    bool apart = false;
    for (int lag = 1; lag <= max_lag; ++lag) {
        if (d[lag] > 0.3 * range) apart = true;
        if (!apart || d[lag] >= 0.1 * range || d[lag] > d[lag - 1] || d[lag] > d[lag + 1]) continue;
        const double a = d[lag - 1] * d[lag - 1], b = d[lag] * d[lag], c = d[lag + 1] * d[lag + 1];
        const double offset = a - 2 * b + c > 0 ? std::clamp(0.5 * (a - c) / (a - 2 * b + c), -0.5, 0.5) : 0.0;
        Repeat r;
        r.stride_s = (lag + offset) * span / n;
        r.strides = std::max(2, static_cast<int>(std::lround(span / r.stride_s)));
        return r;
    }
    return {};
}

}  // namespace

GaitCurves loadGaitFile(const std::string& path, const GaitFileMapping& m) {
    if (m.harmonics < 0) throw std::invalid_argument("loadGaitFile: harmonics must be >= 0");
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    const bool openSim = ext == ".mot" || ext == ".sto";
    const detail::TextTable t = openSim ? detail::parseOpenSim(path) : detail::parseCsv(path);

    // Phase column: percent if the (CSV) file has it, else time.
    const bool percent = !openSim && t.index(m.percent_column) >= 0;
    const std::string phaseCol = percent ? m.percent_column : m.time_column;
    if (t.index(phaseCol) < 0) {
        if (openSim) t.missing(phaseCol);
        throw GaitFileError(path, t.header_line, m.percent_column + "' or '" + m.time_column,
                            "missing column: the file needs a gait percent or a time column");
    }

    std::vector<double> thigh, knee;
    std::string how;
    bool kneeNegated = m.knee_sign == GaitFileMapping::KneeSign::kNegate;
    if (openSim) {
        std::string side = m.side;
        if (side.empty()) side = t.index("hip_flexion_r") >= 0 || t.index("hip_flexion_l") < 0 ? "r" : "l";
        const std::string hipCol = "hip_flexion_" + side, kneeCol = "knee_angle_" + side;
        thigh = t.numbers(hipCol);
        knee = t.numbers(kneeCol);
        const bool pelvis = !m.pelvis_column.empty() && t.index(m.pelvis_column) >= 0;
        if (pelvis) {
            const std::vector<double> tilt = t.numbers(m.pelvis_column);
            for (std::size_t i = 0; i < thigh.size(); ++i) thigh[i] += tilt[i];
        }
        const double scale = t.in_degrees ? 1.0 : kDegPerRad;
        for (double& x : thigh) x *= scale;
        for (double& x : knee) x *= scale;
        if (m.knee_sign == GaitFileMapping::KneeSign::kAuto && !knee.empty())
            kneeNegated = std::accumulate(knee.begin(), knee.end(), 0.0) < 0.0;
        how = "OpenSim " + ext + " (" + (t.in_degrees ? "degrees" : "radians") + "): thigh = " + hipCol +
              (pelvis ? " + " + m.pelvis_column : std::string(" (no pelvis tilt column: pelvis taken as level)")) +
              ", knee flexion = " + (kneeNegated ? "-" : "+") + kneeCol;
    } else {
        thigh = t.numbers(m.thigh_column);
        knee = t.numbers(m.knee_column);
        how = "CSV: thigh = " + m.thigh_column + ", knee flexion = " + (kneeNegated ? "-" : "+") + m.knee_column;
    }
    if (kneeNegated)
        for (double& x : knee) x = -x;

    std::vector<double> phase = t.numbers(phaseCol);
    const std::size_t need = std::max(kMinSamples, 2 * static_cast<std::size_t>(m.harmonics) + 1);
    if (phase.size() < need)
        throw GaitFileError(path, t.row_lines.empty() ? t.header_line : t.row_lines.back(), phaseCol,
                            std::to_string(phase.size()) + " samples; need at least " + std::to_string(need) +
                                " (max of 20 and 2N+1 for N = " + std::to_string(m.harmonics) + " harmonics)");
    requireIncreasing(t, phaseCol, phase);

    GaitCurves g;
    if (percent) {
        for (std::size_t i = 0; i < phase.size(); ++i)
            if (phase[i] < 0.0 || phase[i] > 100.0)
                throw GaitFileError(path, t.row_lines[i], phaseCol, "gait percent " + fmt("%g", phase[i]) +
                                                                        " outside 0..100");
        for (double& p : phase) p /= 100.0;
        g.stride_time_s = m.stride_time_s;
    } else {
        // One cycle: the first and last samples are consecutive heel strikes.
        const double t0 = phase.front(), span = phase.back() - phase.front();
        if (const Repeat r = repeatOf(phase, knee); r.strides > 1)
            throw GaitFileError(path, t.header_line, phaseCol,
                                "the knee repeats every " + fmt("%.4g", r.stride_s) + " s: the file holds about " +
                                    std::to_string(r.strides) + " strides of " + fmt("%.4g", r.stride_s) +
                                    " s, and a gait file is one stride. Keep the rows of one stride (heel strike to "
                                    "the next heel strike, e.g. time " + fmt("%.4g", t0) + " to " +
                                    fmt("%.4g", t0 + r.stride_s) + " s) in a file of its own");
        for (double& p : phase) p = (p - t0) / span;
        g.stride_time_s = span;
    }

    try {
        g.thigh_deg = fitFourier(phase, thigh, m.harmonics);
        g.knee_deg = fitFourier(phase, knee, m.harmonics);
    } catch (const std::invalid_argument& e) {
        throw GaitFileError(path, t.header_line, phaseCol, e.what());
    }
    g.name = m.name.empty() ? std::filesystem::path(path).filename().string() : m.name;
    g.source = "file";
    g.description = "Imported from " + path + " (" + std::to_string(phase.size()) + " samples, phase from " + phaseCol +
                    (percent ? "/100" : " normalised by its span") + "). " + how + ". Fourier fit, " +
                    std::to_string(m.harmonics) + " harmonics: RMS thigh " + fmt("%.3f", rms(g.thigh_deg, phase, thigh)) +
                    " deg, knee " + fmt("%.3f", rms(g.knee_deg, phase, knee)) + " deg." +
                    (g.stride_time_s > 0.0 ? "" : " Stride time unknown (0): give a cycle time.");
    g.citation = "User file " + path;
    g.licence = "As the file's owner states.";
    return g;
}

}  // namespace mrknee::gaits
