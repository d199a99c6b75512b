// mrknee_fit_gaits: fits the built-in gaits' Fourier coefficients from the shared gait data and
// writes gaits/builtin_gaits_data.cpp. The coefficients are generated, never typed, so they can be
// re-derived and checked against the source files.
//
// Usage (from the project root): mrknee_fit_gaits [gait_data_dir] [output.cpp] [harmonics]
//   defaults: ../shared/data/gait  gaits/builtin_gaits_data.cpp  kHarmonics
// Prints, per curve, fit RMS / max error and max |d2| for a range of harmonic counts, to justify
// the choice.

#include "gaits/fourier.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using mrknee::gaits::FourierSeries;
using mrknee::gaits::fitFourier;

namespace {

// 8 harmonics: every curve fits to RMS <= 0.15 deg (the max error, up to 0.84 deg for 'fast' thigh,
// sits at the 0/100 % seam, where the stride means do not close: fast thigh 33.7 vs 32.1 deg), and
// max |d2| matches the data's own second difference. From 10 up, 'fast' thigh max |d2| climbs
// steadily (55 -> 72 rad/s^2 at N = 14) as the series rings at that seam.
constexpr int kHarmonics = 8;
constexpr const char* kSubdir = "camargo2021_AB_levelground";

// Minimal CSV reader: header row of names, then rows of numbers; columns found by name.
struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    std::vector<double> column(const std::string& name) const {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) throw std::runtime_error("CSV has no column '" + name + "'");
        const std::size_t c = static_cast<std::size_t>(it - header.begin());
        std::vector<double> v;
        for (const auto& r : rows) v.push_back(r.at(c));
        return v;
    }
};

std::vector<std::string> splitCsvLine(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
}

Csv readCsv(const fs::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    Csv csv;
    std::string line;
    std::getline(in, line);
    csv.header = splitCsvLine(line);
    while (std::getline(in, line)) {
        if (line.empty() || line == "\r") continue;
        const auto cells = splitCsvLine(line);
        if (cells.size() != csv.header.size()) throw std::runtime_error(path.string() + ": ragged row: " + line);
        std::vector<double> r;
        for (const auto& c : cells) r.push_back(std::stod(c));
        csv.rows.push_back(std::move(r));
    }
    return csv;
}

struct FitStats {
    double rms, max_abs, max_d2;  // deg, deg, deg per phase^2
};

FitStats stats(const FourierSeries& s, const std::vector<double>& p, const std::vector<double>& y) {
    FitStats st{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double e = s.value(p[i]) - y[i];
        st.rms += e * e;
        st.max_abs = std::max(st.max_abs, std::abs(e));
    }
    st.rms = std::sqrt(st.rms / static_cast<double>(p.size()));
    for (int i = 0; i < 2000; ++i) st.max_d2 = std::max(st.max_d2, std::abs(s.d2(i / 2000.0)));
    return st;
}

// Second difference of the samples themselves, as a yardstick for a plausible max |d2|.
double dataMaxD2(const std::vector<double>& y, double h) {
    double m = 0.0;
    for (std::size_t i = 1; i + 1 < y.size(); ++i) m = std::max(m, std::abs(y[i + 1] - 2 * y[i] + y[i - 1]) / (h * h));
    return m;
}

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string num(double x) {
    std::ostringstream os;
    os.precision(17);
    os << x;
    return os.str();
}

std::string fmt(const char* f, double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

std::string array(const std::vector<double>& v) {
    std::string s = "{";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    return s + "}";
}

struct Condition {
    std::string key;    // data file / JSON key
    std::string label;  // phrase for the description
};

const std::string kCitation =
    "Camargo J, Ramanathan A, Flanagan W, Young A (2021). A comprehensive, open-source dataset of lower limb "
    "biomechanics in multiple conditions of stairs, ramps, and level-ground ambulation and transitions. "
    "J Biomech 119:110320. doi:10.1016/j.jbiomech.2021.110320. Data: Mendeley Data doi:10.17632/x78gzbp7n4, "
    "10.17632/gwtkr3hv7r, 10.17632/svzfpxr3fy; trials levelground_ccw_{slow,normal,fast}_01_01 as shipped in "
    "github.com/UMich-CURLY/InEKF-Prosthetics commit 1d56084b83530ae54779fc36c1a6b401c001cbfd.";
const std::string kLicence =
    "Data CC BY 4.0 (Camargo et al. 2021); Fourier coefficients derived from it by mrknee_fit_gaits.";
const std::string kCaveats =
    " Caveats: one subject only (subject ID not given by the source); overground circuit with turn strides "
    "removed; this OpenSim model never reaches 0 deg knee flexion (min ~6 deg), so knee values sit ~5 deg "
    "above clinical norms.";

}  // namespace

int main(int argc, char** argv) try {
    const fs::path dataDir = argc > 1 ? argv[1] : "../shared/data/gait";
    const fs::path outPath = argc > 2 ? argv[2] : "gaits/builtin_gaits_data.cpp";
    const int harmonics = argc > 3 ? std::stoi(argv[3]) : kHarmonics;
    const fs::path dir = dataDir / kSubdir;

    std::ifstream js(dir / "camargo2021_levelground_summary.json");
    if (!js) throw std::runtime_error("cannot open " + (dir / "camargo2021_levelground_summary.json").string());
    const nlohmann::json summary = nlohmann::json::parse(js);

    const std::vector<Condition> conds = {{"normal", "self-selected normal speed"},
                                          {"slow", "self-selected slow speed"},
                                          {"fast", "self-selected fast speed"}};
    std::string sources, entries, errorComments;
    for (const Condition& c : conds) {
        const std::string file = "camargo2021_levelground_" + c.key + ".csv";
        sources += file + ", ";
        const Csv csv = readCsv(dir / file);
        std::vector<double> phase = csv.column("gait_percent");
        for (double& p : phase) p /= 100.0;
        const double stride = summary.at(c.key).at("stride_time_s").get<double>();
        const double speed = summary.at(c.key).at("speed_m_s").get<double>();
        const int strides = summary.at(c.key).at("n_strides").get<int>();

        FourierSeries fits[2];
        const char* cols[2] = {"thigh_sagittal_deg", "knee_flexion_deg"};
        for (int j = 0; j < 2; ++j) {
            const std::vector<double> y = csv.column(cols[j]);
            const double toRadS2 = M_PI / 180.0 / (stride * stride);
            std::printf("%s %s (data max |d2| %.0f rad/s^2 by second difference)\n", c.key.c_str(), cols[j],
                        dataMaxD2(y, 0.01) * toRadS2);
            std::printf("  N   RMS deg  max deg  max|d2| rad/s^2\n");
            for (int n = 6; n <= 14; ++n) {
                const FitStats st = stats(fitFourier(phase, y, n), phase, y);
                std::printf(" %2d  %7.3f  %7.3f  %7.1f%s\n", n, st.rms, st.max_abs, st.max_d2 * toRadS2,
                            n == harmonics ? "  <- used" : "");
            }
            fits[j] = fitFourier(phase, y, harmonics);
            const FitStats st = stats(fits[j], phase, y);
            errorComments += "//   camargo2021-" + c.key + " " + cols[j] + ": RMS " + fmt("%.3f", st.rms) +
                             " deg, max " + fmt("%.3f", st.max_abs) + " deg over the 101 rows; max |d2| " +
                             fmt("%.0f", st.max_d2) + " deg/phase^2 = " + fmt("%.1f", st.max_d2 * toRadS2) +
                             " rad/s^2 at the measured stride time\n";
        }
        const std::string desc =
            "Level-ground overground walking of one able-bodied adult at " + c.label + " (" + fmt("%.2f", speed) +
            " m/s, stride " + fmt("%.3f", stride) + " s), mean of " + std::to_string(strides) +
            " strides (both legs pooled), heel strike from kinematics aligned to force-plate contacts." + kCaveats +
            (c.key == "fast" ? " The fast trial's SD is larger (heel-strike timing jitter ~20 ms)." : "");
        entries += "        GaitCurves{\n            " + quote("camargo2021-" + c.key) + ",\n            " +
                   quote(desc) + ",\n            kCitation, kLicence,\n            " + num(stride) +
                   ",  // stride_time_s (summary.json)\n            " + num(speed) +
                   ",  // speed_mps (summary.json)\n";
        for (int j = 0; j < 2; ++j)
            entries += "            FourierSeries{" + num(fits[j].a0) + ",  // " + cols[j] + "\n" +
                       "                          " + array(fits[j].a) + ",\n" + "                          " +
                       array(fits[j].b) + "},\n";
        entries += "        },\n";
    }
    sources += "camargo2021_levelground_summary.json";

    std::ostringstream o;
    o << "// generated by mrknee_fit_gaits from " << sources << " (" << kSubdir << "); do not edit.\n"
      << "// Regenerate from the project root: <build>/gaits/mrknee_fit_gaits ../shared/data/gait "
         "gaits/builtin_gaits_data.cpp\n"
      << "// Fourier series in phase p = gait_percent/100 with " << harmonics
      << " harmonics, least-squares fit to all rows; degrees.\n"
      << "// Fit error against the CSV means:\n"
      << errorComments << "\n"
      << "#include \"gaits/builtin_gaits_data.h\"\n\n"
      << "namespace mrknee::gaits::detail {\n\n"
      << "namespace {\n"
      << "const char* const kCitation =\n    " << quote(kCitation) << ";\n"
      << "const char* const kLicence = " << quote(kLicence) << ";\n"
      << "}  // namespace\n\n"
      << "const std::vector<GaitCurves>& builtinGaitTable() {\n"
      << "    static const std::vector<GaitCurves> table = {\n"
      << entries << "    };\n"
      << "    return table;\n"
      << "}\n\n"
      << "}  // namespace mrknee::gaits::detail\n";

    // Temporary file then rename, so a failed run never leaves a half-written source behind.
    const fs::path tmp = outPath.string() + ".tmp";
    {
        std::ofstream out(tmp);
        out << o.str();
        if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
    }
    fs::rename(tmp, outPath);
    std::printf("wrote %s\n", outPath.string().c_str());
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "mrknee_fit_gaits: %s\n", e.what());
    return 1;
}
