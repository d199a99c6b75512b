// Tests of loadGaitFile: CSV (percent and time) and OpenSim .mot/.sto round trips, and rejection of
// bad files with located messages.
#include "base/units.h"
#include "gaits/gaits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace g = mrknee::gaits;
namespace fs = std::filesystem;

namespace {


// A synthetic gait with a known 3-harmonic series (the loader fits 8: the extra ones come out ~0).
const g::FourierSeries kThigh{10.0, {15.0, 2.0, -1.0}, {8.0, -1.0, 0.5}};
const g::FourierSeries kKnee{25.0, {-10.0, -12.0, 3.0}, {-20.0, 5.0, 1.0}};
const g::FourierSeries kPelvis{-3.0, {1.0}, {0.5}};

fs::path dir() {
    const fs::path d = fs::path(testing::TempDir()) / "mrknee_gaits_file_test";
    fs::create_directories(d);
    return d;
}

fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

std::string num(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

// Rows of `n` samples over one cycle, p = i / (n - 1) (the last is the next heel strike).
std::string rows(int n, const std::function<std::string(double)>& row) {
    std::string s;
    for (int i = 0; i < n; ++i) s += row(static_cast<double>(i) / (n - 1)) + "\n";
    return s;
}

void expectRoundTrip(const g::GaitCurves& c) {
    double worst = 0;
    for (int i = 0; i < 500; ++i) {
        const double p = i / 500.0;
        worst = std::max({worst, std::abs(c.thigh_deg.value(p) - kThigh.value(p)),
                          std::abs(c.knee_deg.value(p) - kKnee.value(p))});
    }
    EXPECT_LT(worst, 1e-6) << c.name << " max deviation, deg";
}

std::string goodCsv(int n = 101) {
    return "gait_percent,thigh_sagittal_deg,knee_flexion_deg,note\n" + rows(n, [](double p) {
               return num(100 * p) + "," + num(kThigh.value(p)) + "," + num(kKnee.value(p)) + ",ok";
           });
}

// Expects loadGaitFile to throw a GaitFileError whose message names the file and contains `parts`.
void expectRejected(const fs::path& p, const std::vector<std::string>& parts, const g::GaitFileMapping& m = {}) {
    try {
        g::loadGaitFile(p.string(), m);
        ADD_FAILURE() << p << " was accepted";
    } catch (const g::GaitFileError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
        for (const auto& s : parts) EXPECT_NE(msg.find(s), std::string::npos) << "'" << s << "' not in: " << msg;
    }
}

}  // namespace

TEST(GaitsFile, CsvPercentRoundTrip) {
    const fs::path p = write("percent.csv", goodCsv());
    g::GaitFileMapping m;
    m.stride_time_s = 1.1;
    const g::GaitCurves c = g::loadGaitFile(p.string(), m);
    expectRoundTrip(c);
    EXPECT_EQ(c.name, "percent.csv");
    EXPECT_EQ(c.stride_time_s, 1.1);
    EXPECT_EQ(c.thigh_deg.harmonics(), 8);
    EXPECT_EQ(g::loadGaitFile(p.string()).stride_time_s, 0.0);  // percent files carry no time
}

TEST(GaitsFile, CsvTimeRoundTripWithCustomColumns) {
    const double t0 = 3.7, T = 1.23;
    const fs::path p = write("time.csv", "# exported by a test\nt_s,thigh,knee_ext\n" + rows(61, [&](double q) {
                                             return num(t0 + T * q) + "," + num(kThigh.value(q)) + "," +
                                                    num(-kKnee.value(q));
                                         }));
    g::GaitFileMapping m;
    m.time_column = "t_s";
    m.thigh_column = "thigh";
    m.knee_column = "knee_ext";
    m.knee_sign = g::GaitFileMapping::KneeSign::kNegate;
    m.name = "mine";
    const g::GaitCurves c = g::loadGaitFile(p.string(), m);
    expectRoundTrip(c);
    EXPECT_NEAR(c.stride_time_s, T, 1e-12);
    EXPECT_EQ(c.name, "mine");
    EXPECT_NE(c.description.find("-knee_ext"), std::string::npos) << c.description;
}

TEST(GaitsFile, OpenSimMotGait2392Degrees) {
    // gait2392 convention: knee_angle = -flexion; thigh = hip_flexion + pelvis_tilt.
    const double T = 1.05;
    const std::string header =
        "Coordinates\nversion=1\nnRows=81\nnColumns=5\ninDegrees=yes\n\n"
        "Units are S.I. units (second, meters, Newtons, ...)\nAngles are in degrees.\n\nendheader\n"
        "time\tpelvis_tilt\thip_flexion_r\tknee_angle_r\tankle_angle_r\n";
    const fs::path p = write("ik.mot", header + rows(81, [&](double q) {
                                           return num(T * q) + "\t" + num(kPelvis.value(q)) + "\t" +
                                                  num(kThigh.value(q) - kPelvis.value(q)) + "\t" +
                                                  num(-kKnee.value(q)) + "\t 0.0";
                                       }));
    const g::GaitCurves c = g::loadGaitFile(p.string());
    expectRoundTrip(c);
    EXPECT_NEAR(c.stride_time_s, T, 1e-12);
    EXPECT_NE(c.description.find("-knee_angle_r"), std::string::npos) << c.description;
    EXPECT_NE(c.description.find("pelvis_tilt"), std::string::npos) << c.description;
}

TEST(GaitsFile, OpenSimStoRadiansLeftFlexionPositive) {
    // Rajagopal convention (knee_angle = +flexion), radians, left side only, no pelvis column.
    const fs::path p = write("ik.STO", "inDegrees=no\nendheader\ntime hip_flexion_l knee_angle_l\n" +
                                           rows(40, [&](double q) {
                                               return num(2 + 0.9 * q) + "  " + num(kThigh.value(q) / mrknee::kDegPerRad) +
                                                      "  " + num(kKnee.value(q) / mrknee::kDegPerRad);
                                           }));
    const g::GaitCurves c = g::loadGaitFile(p.string());
    expectRoundTrip(c);
    EXPECT_NEAR(c.stride_time_s, 0.9, 1e-12);
    EXPECT_NE(c.description.find("+knee_angle_l"), std::string::npos) << c.description;
    EXPECT_NE(c.description.find("radians"), std::string::npos);
}

TEST(GaitsFile, BadFilesAreRejectedWithLocation) {
    const std::string head = "gait_percent,thigh_sagittal_deg,knee_flexion_deg,note\n";
    auto withLine = [&](int dataRow, const std::string& replacement) {  // dataRow 0 = line 2
        std::string s = goodCsv();
        std::size_t pos = s.find('\n');
        for (int i = 0; i < dataRow; ++i) pos = s.find('\n', pos + 1);
        const std::size_t end = s.find('\n', pos + 1);
        return s.substr(0, pos + 1) + replacement + s.substr(end);
    };
    expectRejected(write("nocol.csv", "gait_percent,thigh_sagittal_deg\n0,1\n"),
                   {":1:", "knee_flexion_deg", "missing column"});
    expectRejected(write("nophase.csv", "x,thigh_sagittal_deg,knee_flexion_deg\n0,1,2\n"),
                   {":1:", "gait_percent", "time", "missing column"});
    expectRejected(write("nan.csv", withLine(3, "3,10,nan,ok")), {":5:", "knee_flexion_deg", "non-finite"});
    expectRejected(write("inf.csv", withLine(5, "5,-inf,20,ok")), {":7:", "thigh_sagittal_deg", "non-finite"});
    expectRejected(write("garbled.csv", withLine(2, "2,12.3abc,20,ok")),
                   {":4:", "thigh_sagittal_deg", "not a number", "12.3abc", "column 2"});
    expectRejected(write("emptycell.csv", withLine(2, "2,,20,ok")), {":4:", "thigh_sagittal_deg", "empty cell"});
    expectRejected(write("ragged.csv", withLine(6, "6,1,2")), {":8:", "3 cells", "4 columns"});
    expectRejected(write("nonmono.csv", withLine(8, "7,10,20,ok")), {":10:", "gait_percent", "increasing"});
    expectRejected(write("range.csv", withLine(100, "101,10,20,ok")), {":102:", "gait_percent", "0..100"});
    expectRejected(write("few.csv", goodCsv(15)), {":16:", "15 samples", "at least 20"});
    g::GaitFileMapping many;
    many.harmonics = 12;
    expectRejected(write("few25.csv", goodCsv(22)), {"22 samples", "at least 25"}, many);
    expectRejected(write("empty.csv", ""), {":1:", "empty"});
    expectRejected(write("blank.csv", " \n\n  \r\n"), {":1:", "empty"});
    expectRejected(write("binary.csv", std::string("PK\x03\x04\x14\0\0\0garbage", 15)), {":1:", "binary"});
    expectRejected(write("binary2.csv", head + "1,2,3,ok\n\x01\x7f\xff,1,2,3\n"), {":3:", "binary"});
    expectRejected(dir() / "does_not_exist.csv", {"cannot open"});
    // OpenSim specifics.
    expectRejected(write("noend.mot", "inDegrees=yes\ntime\thip_flexion_r\tknee_angle_r\n0\t1\t2\n"), {"endheader"});
    expectRejected(write("deg.mot", "inDegrees=maybe\nendheader\ntime\thip_flexion_r\tknee_angle_r\n"),
                   {":1:", "inDegrees"});
    expectRejected(write("noknee.mot", "inDegrees=yes\nendheader\ntime\thip_flexion_r\n0\t1\n"),
                   {":3:", "knee_angle_r", "missing column"});
    std::string mot = "inDegrees=yes\nendheader\ntime\thip_flexion_r\tknee_angle_r\n";
    for (int i = 0; i < 30; ++i) mot += num(i == 17 ? 0.1 : 0.01 * i) + "\t1\t-20\n";
    expectRejected(write("backtime.mot", mot), {":21:", "time", "increasing"});
}
