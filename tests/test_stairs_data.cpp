// The stair data of Camargo et al. 2021 (15 adults, LocoHub's aggregate; shared data folder
// camargo2021_stairs, whose README.txt and summary.json give every number quoted here): the
// camargo2021-stair-{ascent,descent} gaits against their CSVs and landmarks, and the stair stances'
// ground reactions (biomech/grf_data.h) against theirs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "biomech/grf_data.h"
#include "csv_column.h"
#include "gaits/gaits.h"
#include "program_run.h"

namespace g = mrknee::gaits;
namespace b = mrknee::biomech;
namespace fs = std::filesystem;
using mrknee::testing::csvColumn;
using mrknee::testing::runProgram;

namespace {

const fs::path kStairsDir = fs::path(MRKNEE_GAIT_DATA_DIR) / "camargo2021_stairs";
const char* const kDirections[] = {"ascent", "descent"};

fs::path csvOf(const std::string& direction) { return kStairsDir / ("camargo2021_stair_" + direction + ".csv"); }
const g::GaitCurves& gaitOf(const std::string& direction) { return g::builtinGait("camargo2021-stair-" + direction); }

struct FitError {
  double rms, max;
};
FitError fitError(const g::FourierSeries& s, const std::vector<double>& pct, const std::vector<double>& y) {
  FitError e{0, 0};
  for (std::size_t i = 0; i < pct.size(); ++i) {
    const double d = s.value(pct[i] / 100) - y[i];
    e.rms += d * d;
    e.max = std::max(e.max, std::abs(d));
  }
  e.rms = std::sqrt(e.rms / static_cast<double>(pct.size()));
  return e;
}

// The largest (sign +1) or smallest (-1) value of a curve over [from, to] % of the cycle, and where.
struct Extreme {
  double value, pct;
};
Extreme extreme(const g::FourierSeries& s, double from, double to, int sign) {
  Extreme x{s.value(from / 100), from};
  for (double pct = from; pct <= to; pct += 0.1)
    if (sign * s.value(pct / 100) > sign * x.value) x = {s.value(pct / 100), pct};
  return x;
}

}  // namespace

// Measured with mrknee_fit_gaits (its table; the comment atop gaits/builtin_gaits_data.cpp), 8 harmonics:
// ascent thigh RMS 0.089 / max 0.554 deg, knee 0.066 / 0.406; descent thigh 0.052 / 0.276, knee 0.049 /
// 0.227. The max sits at row 6 (ascent) / 10 (descent), the source's own 0/100 % seam moved there by the
// re-referencing to foot contact, where the subject-mean cycle does not close (summary.json
// wrap_mismatch_deg: thigh 1.29 / 0.56, knee 0.93 / 0.43): a periodic series misses about half of that
// step, and 14 harmonics still leave 0.46 deg on ascent thigh. The bounds are those errors rounded up.
TEST(StairGaits, ReproduceTheirCsv) {
  if (!fs::exists(kStairsDir)) GTEST_SKIP() << "stair data not found at " << kStairsDir;
  struct Bound {
    const char* direction;
    double rms, max;  // deg
  };
  for (const Bound& bd : {Bound{"ascent", 0.1, 0.6}, Bound{"descent", 0.06, 0.3}}) {
    const std::string d = bd.direction;
    const std::vector<double> pct = csvColumn(csvOf(d), "gait_percent");
    ASSERT_EQ(pct.size(), 101u);
    const FitError thigh = fitError(gaitOf(d).thigh_deg, pct, csvColumn(csvOf(d), "thigh_sagittal_deg"));
    const FitError knee = fitError(gaitOf(d).knee_deg, pct, csvColumn(csvOf(d), "knee_flexion_deg"));
    EXPECT_LT(thigh.rms, bd.rms) << d << " thigh RMS, deg";
    EXPECT_LT(thigh.max, bd.max) << d << " thigh max, deg";
    EXPECT_LT(knee.rms, bd.rms) << d << " knee RMS, deg";
    EXPECT_LT(knee.max, bd.max) << d << " knee max, deg";
  }
}

// README.txt "Results": ascent knee 62 deg at contact, max 86 at 85 %, stance minimum 9 at 53 %; thigh
// max 48 at 94 %, min 2 at 56 %. Descent knee 12 at contact, max 87 at 66 %; thigh max 30 at 74 %, min
// 2 at 37 % (summary.json landmarks to 0.1 deg: 62.0, 85.8, 9.2, 48.5, 2.4; 12.1, 87.0, 29.7, 1.6).
// Values within 0.15 deg: the landmarks' 0.05 deg rounding plus the fit's error away from the seam
// (RMS <= 0.09 deg above; the seam rows 6 / 10 hold no landmark, and the 0 % and 100 % rows are the
// same source sample, so contact is not at a seam). Measured: all within 0.08 deg. Where: within 1.5 %
// of the cycle, as the level gait's peak (test_gaits.cpp): on a flat extreme the continuous curve's
// extreme may sit between the whole-percent rows the summary read it from.
TEST(StairGaits, LandmarksOfTheData) {
  const g::GaitCurves& up = gaitOf("ascent");
  const g::GaitCurves& down = gaitOf("descent");
  const double tol = 0.15;
  EXPECT_NEAR(up.knee_deg.value(0), 62.0, tol) << "ascent knee at contact, deg";
  EXPECT_NEAR(down.knee_deg.value(0), 12.1, tol) << "descent knee at contact, deg";
  struct Landmark {
    const g::FourierSeries& curve;
    double from, to;
    int sign;
    double value, pct;
    const char* what;
  };
  const Landmark marks[] = {
      {up.knee_deg, 60, 100, +1, 85.8, 85, "ascent knee swing peak"},
      {up.knee_deg, 20, 67, -1, 9.2, 53, "ascent knee stance minimum"},
      {up.thigh_deg, 60, 100, +1, 48.5, 94, "ascent thigh maximum"},
      {up.thigh_deg, 20, 80, -1, 2.4, 56, "ascent thigh minimum"},
      {down.knee_deg, 20, 100, +1, 87.0, 66, "descent knee peak"},
      {down.thigh_deg, 50, 100, +1, 29.7, 74, "descent thigh maximum"},
      {down.thigh_deg, 10, 60, -1, 1.6, 37, "descent thigh minimum"},
  };
  for (const Landmark& m : marks) {
    const Extreme x = extreme(m.curve, m.from, m.to, m.sign);
    EXPECT_NEAR(x.value, m.value, tol) << m.what << ", deg";
    EXPECT_NEAR(x.pct, m.pct, 1.5) << m.what << ", % of the cycle";
  }
}

TEST(StairGaits, MetadataAndCaveats) {
  for (const std::string d : kDirections) {
    const g::GaitCurves& c = gaitOf(d);
    EXPECT_EQ(c.thigh_deg.harmonics(), 8) << d;
    EXPECT_EQ(c.knee_deg.harmonics(), 8) << d;
    // No tread depth in the data, so no horizontal speed, and no flight pitch (treads are level).
    EXPECT_EQ(c.speed_mps, 0.0) << d;
    EXPECT_EQ(c.incline_deg, 0.0) << d;
    for (const char* caveat : {"POOLED", "ESTIMATED foot contact", "BETWEEN subjects", "102, 127, 152, 178 mm"})
      EXPECT_NE(c.description.find(caveat), std::string::npos) << d << ": " << caveat;
    EXPECT_NE(c.citation.find("doi:10.1016/j.jbiomech.2021.110320"), std::string::npos);
    EXPECT_NE(c.citation.find("jmontp/LocoHub commit 2da8a3103d15651192a0bafcacf5847d7c63de15"), std::string::npos);
    EXPECT_NE(c.licence.find("CC BY 4.0"), std::string::npos);
  }
  // summary.json stride_time_s_estimate (README.txt: ~1.17 s, ~103 steps/min; ~1.07 s, ~112).
  EXPECT_DOUBLE_EQ(gaitOf("ascent").stride_time_s, 1.165);
  EXPECT_DOUBLE_EQ(gaitOf("descent").stride_time_s, 1.072);
}

// `gait list` shows them; a walking scenario on a stair gait asks for the speed it lacks.
TEST(StairGaits, ListedAndSpeedAskedFor) {
  const auto list = runProgram("gait list");
  ASSERT_EQ(list.status, 0) << list.output;
  for (const std::string d : kDirections)
    EXPECT_NE(list.output.find("camargo2021-stair-" + d), std::string::npos) << list.output;
  const auto show = runProgram("gait show camargo2021-stair-descent");
  ASSERT_EQ(show.status, 0) << show.output;
  EXPECT_NE(show.output.find("stride 1.072 s, speed 0.000 m/s"), std::string::npos) << show.output;
  const auto walk = runProgram("simulate --set mode=walk --set gait.source=camargo2021-stair-ascent --out /nonexistent/never");
  EXPECT_EQ(walk.status, 2) << walk.output;
  EXPECT_NE(walk.output.find("walk.speed_mps"), std::string::npos) << walk.output;
}

// The CSV's cells, verbatim: the same decimals parse to the same doubles; 'nan' stays NaN.
TEST(StairGrf, MatchesItsCsv) {
  if (!fs::exists(kStairsDir)) GTEST_SKIP() << "stair data not found at " << kStairsDir;
  for (const std::string d : kDirections) {
    const b::StairGrfCurve& c = b::camargoStairGrfCurves()[d == "ascent" ? 0 : 1];
    EXPECT_EQ(std::string(c.name), d);
    const std::vector<double> v = csvColumn(csvOf(d), "vertical_grf_bw"), ap = csvColumn(csvOf(d), "ap_grf_bw");
    ASSERT_EQ(v.size(), 101u);
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_EQ(std::isnan(c.vertical_bw[i]), std::isnan(v[i])) << d << " row " << i;
      EXPECT_EQ(std::isnan(c.ap_bw[i]), std::isnan(ap[i])) << d << " row " << i;
      if (!std::isnan(v[i])) {
        EXPECT_EQ(c.vertical_bw[i], v[i]) << d << " row " << i;
      }
      if (!std::isnan(ap[i])) {
        EXPECT_EQ(c.ap_bw[i], ap[i]) << d << " row " << i;
      }
    }
  }
}

// README.txt: the plates saw the stance only from the source's heel-strike event on, 5.96 % (ascent) /
// 10.02 % (descent) after contact, so the rows before 6 / 11 % are not recorded; stance 67.3 / 65.6 %
// (vertical below 0.02 BW); vertical peaks 1.035 and 1.098 BW / 1.245 (recorded part) and 0.906; fore-aft
// -0.077..0.044 / -0.105..0.112 BW (summary.json landmarks to 3 decimals, so within 0.001: a
// half-way value such as the CSV's -0.0775 may round either way).
TEST(StairGrf, UnrecordedStaysNaNAndLandmarksHold) {
  struct Expect {
    b::StairDirection dir;
    double first, stance, peak1, peak2, apMin, apMax;
  };
  const Expect expects[] = {{b::StairDirection::kAscent, 0.06, 0.673, 1.035, 1.098, -0.077, 0.044},
                            {b::StairDirection::kDescent, 0.11, 0.656, 1.245, 0.906, -0.105, 0.112}};
  for (const Expect& e : expects) {
    const b::StairGrfCurve& c = b::camargoStairGrfCurves()[static_cast<int>(e.dir)];
    EXPECT_DOUBLE_EQ(c.first_recorded, e.first) << c.name;
    EXPECT_DOUBLE_EQ(c.stance_fraction, e.stance) << c.name;
    const int first = static_cast<int>(std::lround(c.first_recorded * 100));
    double apMin = 1e9, apMax = -1e9;
    for (int i = 0; i <= 100; ++i) {
      EXPECT_EQ(std::isnan(c.vertical_bw[i]), i < first) << c.name << " row " << i;
      EXPECT_EQ(std::isnan(c.ap_bw[i]), i < first) << c.name << " row " << i;
      if (i < first) continue;
      apMin = std::min(apMin, c.ap_bw[i]), apMax = std::max(apMax, c.ap_bw[i]);
      // Toe-off as the data defines it: the vertical reaction falls below 0.02 BW there and stays.
      if (i > 100 * c.stance_fraction) {
        EXPECT_LT(c.vertical_bw[i], 0.02) << c.name << " row " << i;
      } else if (i + 1 < 100 * c.stance_fraction) {
        EXPECT_GT(c.vertical_bw[i], 0.02) << c.name << " row " << i;
      }
    }
    EXPECT_NEAR(apMin, e.apMin, 0.001) << c.name;
    EXPECT_NEAR(apMax, e.apMax, 0.001) << c.name;
    // The two vertical peaks: either side of the stance's middle.
    const int mid = static_cast<int>(50 * c.stance_fraction);
    EXPECT_NEAR(*std::max_element(c.vertical_bw + first, c.vertical_bw + mid), e.peak1, 0.001) << c.name;
    EXPECT_NEAR(*std::max_element(c.vertical_bw + mid, c.vertical_bw + 101), e.peak2, 0.001) << c.name;
    // The sampler: NaN wherever an unrecorded sample is a neighbour, linear between recorded ones.
    EXPECT_TRUE(std::isnan(b::measuredStairGrf(e.dir, 0.0).vertical_bw)) << c.name;
    EXPECT_TRUE(std::isnan(b::measuredStairGrf(e.dir, c.first_recorded - 0.005).ap_bw)) << c.name;
    const double justIn = c.first_recorded + 0.0025;  // a quarter of the way to the next sample
    EXPECT_NEAR(b::measuredStairGrf(e.dir, justIn).vertical_bw,
                0.75 * c.vertical_bw[first] + 0.25 * c.vertical_bw[first + 1], 1e-12) << c.name;
    const b::GrfSample s = b::measuredStairGrf(e.dir, 0.305);
    EXPECT_NEAR(s.vertical_bw, 0.5 * (c.vertical_bw[30] + c.vertical_bw[31]), 1e-12) << c.name;
    EXPECT_NEAR(s.ap_bw, 0.5 * (c.ap_bw[30] + c.ap_bw[31]), 1e-12) << c.name;
    EXPECT_EQ(b::measuredStairGrf(e.dir, 0.9).vertical_bw, 0.0) << c.name;  // swing
  }
}
