// Walking failures traced to their knee cause (issue 21, item 4), and the stance
// ground reaction against the measured one: the rules on synthetic rows, and a
// provoked fall through metrics.json and a sweep row.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "biomech/grf_data.h"
#include "biomech/knee_model.h"
#include "biomech/run.h"
#include "biomech/stance_grf.h"
#include "biomech/walk_contacts.h"
#include "io/outputs.h"
#include "program_run.h"
#include "studies/sweeps/engine.h"

using namespace mrknee;
namespace fs = std::filesystem;
using biomech::FailureKind;
using biomech::KneeCause;

namespace {

// A stance of `duration` s sampled so that the 101-point grid of stanceGrfRms
// falls on samples (every tenth of 1001), from the measured curve at `curve_speed`
// plus constant offsets (BW).
biomech::StanceGrfRms rmsOfShifted(double duration, double curve_speed, double metric_speed, double cy, double cx) {
  std::vector<double> t, fy, fx;
  const double f = biomech::measuredStanceFraction(curve_speed);
  for (int i = 0; i <= 1000; ++i) {
    const double s = i / 1000.0;
    const biomech::GrfSample m = biomech::measuredGrf(curve_speed, s * f);
    t.push_back(2.0 + s * duration), fy.push_back(m.vertical_bw + cy), fx.push_back(m.ap_bw + cx);
  }
  return biomech::stanceGrfRms(t, fy, fx, metric_speed);
}

}  // namespace

TEST(StanceGrf, RmsIsZeroOnTheMeasuredStanceAndTheOffsetOnAShiftedOne) {
  // Speeds: Camargo's normal curve itself and one between slow and normal
  // (grf_data.cpp); durations longer and shorter than the data's stance
  // (0.60 x 1.16 s = 0.69 s at normal), which the time normalisation absorbs.
  // The grid points are samples, so the only error is rounding: 1e-12 BW.
  for (double v : {biomech::camargoGrfCurves()[1].speed_mps, 1.0})
    for (double duration : {0.55, 0.80}) {
      const auto same = rmsOfShifted(duration, v, v, 0, 0);
      EXPECT_NEAR(same.vertical_bw, 0.0, 1e-12) << v << " " << duration;
      EXPECT_NEAR(same.fore_aft_bw, 0.0, 1e-12) << v << " " << duration;
      // A constant offset c at every point: the RMS is |c|.
      const auto shifted = rmsOfShifted(duration, v, v, 0.05, -0.03);
      EXPECT_NEAR(shifted.vertical_bw, 0.05, 1e-12) << v << " " << duration;
      EXPECT_NEAR(shifted.fore_aft_bw, 0.03, 1e-12) << v << " " << duration;
    }
  // The measured curve of another speed is not the reference: Camargo's fast
  // first peak is 1.29 BW against normal's 1.04 (shared/data/grf README), so the
  // fast stance scored at the normal speed is well above 0.05 BW.
  const auto& c = biomech::camargoGrfCurves();
  EXPECT_GT(rmsOfShifted(0.6, c[2].speed_mps, c[1].speed_mps, 0, 0).vertical_bw, 0.05);
  // Fewer than two samples: nothing to compare.
  EXPECT_EQ(biomech::stanceGrfRms({1.0}, {1.0}, {0.0}, 1.2).vertical_bw, 0.0);
}

namespace {

// Synthetic walking rows at 1 kHz over strides of 1 s: the foot in contact
// (vertical reaction fy, pylon load, knee) as the test writes them.
struct Rows {
  biomech::Scenario sc;
  std::vector<biomech::SampleRow> rows;
  std::vector<biomech::WalkRow> w;
  double bw;
  Rows(double from_s, double to_s) {
    sc.mode = biomech::Mode::Walk;
    sc.gait.cycle_s = 1.0;
    bw = biomech::bodyWeight(sc);
    for (int i = static_cast<int>(std::lround(from_s * 1000)); i < std::lround(to_s * 1000); ++i) {
      biomech::SampleRow r{};
      r.time_s = i / 1000.0;
      r.gait_percent = std::fmod(r.time_s, 1.0) * 100;
      rows.push_back(r);
      biomech::WalkRow x{};
      x.heel_gap_m = x.toe_gap_m = 0.02;  // in the air
      w.push_back(x);
    }
  }
  size_t at(double t) const { return static_cast<size_t>(std::lround((t - rows.front().time_s) * 1000)); }
  // The foot on the ground over [a, b) with this reaction and pylon load (N).
  void contact(double a, double b, double fy, double load) {
    for (size_t i = at(a); i < at(b); ++i) {
      w[i].grf_y_n = fy, w[i].pylon_load_n = load;
      w[i].heel_gap_m = w[i].toe_gap_m = -0.001;
      w[i].heel_force_n = fy;
    }
  }
  void knee(double a, double b, double deg) {
    for (size_t i = at(a); i < at(b); ++i) rows[i].knee_deg = deg;
  }
  // The walking pattern's knee over [a, b): linear from deg0 to deg1.
  void kneeRef(double a, double b, double deg0, double deg1) {
    for (size_t i = at(a); i < at(b); ++i) rows[i].knee_ref_deg = deg0 + (deg1 - deg0) * (i - at(a)) / double(at(b) - at(a));
  }
};

}  // namespace

TEST(WalkFailures, EachKneeCauseOnSyntheticRows) {
  // Three strides from the loaded start at 30 %. The thresholds: contact 20 N,
  // buckling past 25 deg above 0.5 BW (scenario defaults), flexed landing above 20 deg.
  Rows r(0.3, 2.6);
  const double bw = r.bw;
  r.contact(0.3, 0.6, 700, 700);     // the start's stance (not a landing), straight knee
  r.contact(0.85, 0.87, 100, 50);    // stride 0's swing: the toe strikes the ground (trip)
  r.knee(0.8, 0.9, 40);
  r.contact(1.0, 1.6, 700, 0.8 * bw);  // stride 1: lands at 19 deg (not flexed), buckles at 1.2
  r.knee(1.0, 1.1, 19);
  r.knee(1.2, 1.3, 30);
  r.contact(1.6, 1.62, 15, 10);      // below the contact threshold: the same foot
  r.contact(1.62, 1.64, 25, 10);     // back above it without leaving the ground: not a trip
  r.contact(2.0, 2.45, 700, 0.8 * bw);  // stride 2: lands at 21 deg, flexes to 30 under load
  r.knee(2.0, 2.05, 21);
  r.knee(2.05, 2.45, 30);
  for (size_t i = r.at(2.5); i < r.at(2.55); ++i) r.w[i].extension_timeout = true;

  auto trace = [&](double fall) { return biomech::walkFailures(r.sc, r.rows, r.w, fall); };
  const auto events = biomech::walkFailures(r.sc, r.rows, r.w, std::nullopt);
  std::ostringstream all;
  for (const auto& e : events) all << biomech::describeFailure(e) << "\n";
  ASSERT_EQ(events.size(), 5u) << all.str();
  struct Want {
    FailureKind kind;
    KneeCause cause;
    double time_s, knee_deg;
    int stride;
  } want[] = {{FailureKind::Trip, KneeCause::ToeCatch, 0.85, 40, 0},
              {FailureKind::Buckling, KneeCause::FlexionUnderLoad, 1.2, 30, 1},
              {FailureKind::Landing, KneeCause::FlexedLanding, 2.0, 21, 2},
              {FailureKind::Buckling, KneeCause::FlexedLanding, 2.05, 30, 2},
              {FailureKind::Catch, KneeCause::ExtensionTimeout, 2.5, 0, 2}};
  for (size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].kind, want[i].kind) << i << "\n" << all.str();
    EXPECT_EQ(events[i].cause, want[i].cause) << i << "\n" << all.str();
    EXPECT_NEAR(events[i].time_s, want[i].time_s, 1e-9) << i;
    EXPECT_NEAR(events[i].knee_deg, want[i].knee_deg, 1e-9) << i;
    EXPECT_EQ(events[i].stride, want[i].stride) << i;
    EXPECT_NEAR(events[i].gait_percent, (want[i].time_s - want[i].stride) * 100, 1e-6) << i;
  }
  // A fall is traced to the last knee event within one stride before it.
  const auto late = trace(2.59);
  EXPECT_EQ(late.back().kind, FailureKind::Fall);
  EXPECT_EQ(late.back().cause, KneeCause::ExtensionTimeout);
  EXPECT_NEAR(late.back().cause_time_s, 2.5, 1e-9);
  // Before the catch gave up: the buckling of a flexed landing, traced to the landing itself.
  const auto early = trace(2.3);
  EXPECT_EQ(early.back().cause, KneeCause::FlexedLanding);
  EXPECT_NEAR(early.back().cause_time_s, 2.0, 1e-9);
  EXPECT_NEAR(early.back().cause_knee_deg, 21, 1e-9);
  EXPECT_EQ(biomech::describeFailure(early.back()),
            "fall at 2.30 s (stride 2, 30 %): flexed-landing, knee 21.0 deg at 2.00 s");
  // Nothing within a stride before it: unknown, with the knee at the fall.
  Rows quiet(0.3, 2.0);
  quiet.contact(0.3, 0.6, 700, 700);
  quiet.knee(1.9, 2.0, 12);
  const auto unknown = biomech::walkFailures(quiet.sc, quiet.rows, quiet.w, 1.95);
  ASSERT_EQ(unknown.size(), 1u);
  EXPECT_EQ(unknown.back().cause, KneeCause::Unknown);
  EXPECT_TRUE(std::isnan(unknown.back().cause_time_s));
  EXPECT_EQ(biomech::describeFailure(unknown.back()), "fall at 1.95 s (stride 1, 95 %): unknown, knee 12.0 deg");
}

TEST(WalkFailures, AFallKeepsItsStridesTimeAndKneeCauseInMetricsJsonAndTheSweepRow) {
  // A damper 10 times the seed's: the knee can neither flex for swing nor extend
  // for the landing (README, Walking: every controller falls at the first
  // toe-off). Three strides, all evaluated, so stride 0 completes before the fall.
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  s.damper_force_scale = 10;
  s.sim.cycles = 3;
  s.sim.eval_cycles = 3;
  const auto model = biomech::describe(s);
  const biomech::RunResult r = biomech::run(model);
  ASSERT_FALSE(r.complete);
  ASSERT_TRUE(r.gait);
  const biomech::FailureEvent* fall = r.gait->fall();
  ASSERT_NE(fall, nullptr) << r.failure;
  const double T = model->scenario.gait.cycle_s;
  // The fall is the sample the run stopped at, the hip twice walk.fall_drop_mm below its path.
  EXPECT_DOUBLE_EQ(fall->time_s, r.rows.back().time_s);
  EXPECT_LT(r.walk_rows.back().hip_y_m, r.walk_rows.back().hip_nominal_y_m - 2 * s.walk.fall_drop_m);
  EXPECT_EQ(fall->stride, static_cast<int>(std::floor(fall->time_s / T)));
  // Traced to a flexed landing: at the cause's time the foot's reaction has just
  // crossed the contact threshold (the onset) with the knee past 20 deg, within
  // a stride before the fall.
  EXPECT_EQ(fall->cause, KneeCause::FlexedLanding) << r.failure;
  const auto i = static_cast<size_t>(std::find_if(r.rows.begin(), r.rows.end(), [&](const biomech::SampleRow& x) {
                                       return x.time_s >= fall->cause_time_s - 1e-9;
                                     }) - r.rows.begin());
  ASSERT_GT(i, 0u);
  ASSERT_LT(i, r.rows.size());
  EXPECT_GT(r.walk_rows[i].grf_y_n, s.walk.contact_threshold_n);
  EXPECT_LE(r.walk_rows[i - 1].grf_y_n, s.walk.contact_threshold_n);
  EXPECT_GT(r.rows[i].knee_deg, biomech::kFlexedLandingDeg);
  EXPECT_DOUBLE_EQ(fall->cause_knee_deg, r.rows[i].knee_deg);
  EXPECT_GT(fall->cause_time_s, fall->time_s - T);
  EXPECT_NE(r.failure.find(biomech::describeFailure(*fall)), std::string::npos) << r.failure;

  // metrics.json: the fall, its cause, how far the walk got and its strides.
  const auto j = nlohmann::json::parse(io::metricsJson(model->scenario, r));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["falls"], 1);
  const int completed = static_cast<int>(std::floor(fall->time_s / T));  // strides whose end the run reached
  EXPECT_GE(completed, 1);
  EXPECT_EQ(j["strides_completed"], completed);
  EXPECT_EQ(j["strides_evaluated"], completed);  // every stride is evaluated here
  EXPECT_EQ(j["strides"].size(), static_cast<size_t>(completed));
  EXPECT_DOUBLE_EQ(j["fall_time_s"].get<double>(), fall->time_s);
  EXPECT_EQ(j["fall_cause"], "flexed-landing");
  ASSERT_FALSE(j["failures"].empty());
  EXPECT_EQ(j["failures"].back()["kind"], "fall");
  EXPECT_DOUBLE_EQ(j["failures"].back()["cause_time_s"].get<double>(), fall->cause_time_s);
  EXPECT_TRUE(j["stride_mean"].contains("grf_vertical_rms_bw"));
  EXPECT_TRUE(j["stride_sd"].contains("grf_fore_aft_rms_bw"));
  EXPECT_FALSE(j.contains("rms_error_deg"));  // the evaluated window's aggregates: not of this run
  // Every flat number of it has its sweep column.
  const auto& cols = sweeps::sweepMetricColumns();
  for (const auto& [k, v] : j.items())
    if (v.is_number() && k != "samples_recorded") {  // a count of rows, not a metric
      EXPECT_NE(std::find(cols.begin(), cols.end(), k), cols.end()) << k;
    }

  // The same condition in a sweep beside one that walks: status fell, the row's
  // figures are metrics.json's, the error names the fall and its cause.
  const sweeps::SweepSpec spec = sweeps::parseSweep(
      "set: {mode: walk, sim.cycles: 3, sim.eval_cycles: 3}\n"
      "list:\n  - {damper.force_scale: 10}\n  - {damper.force_scale: 1}\n",
      "test.yaml", "");
  const fs::path dir = fs::temp_directory_path() / ("mrknee_walk_fall_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  sweeps::SweepRunOptions o;
  o.out_dir = dir.string(), o.jobs = 2, o.plots = false;
  const sweeps::SweepSummary sum = sweeps::runSweep(spec, o);
  EXPECT_EQ(sum.failed, 1u);  // a fall fails the sweep (exit 3), as before it had a status
  std::istringstream csv(mrknee::testing::slurp(dir / "results.csv"));
  std::vector<std::vector<std::string>> table;
  for (std::string line; std::getline(csv, line);) {
    std::vector<std::string> cells;
    // The error is the last, quoted field; the others hold no commas.
    const size_t quote = line.find('"');
    std::istringstream head(line.substr(0, quote == std::string::npos ? line.size() : quote));
    for (std::string c; std::getline(head, c, ',');) cells.push_back(c);
    if (quote != std::string::npos) cells.push_back(line.substr(quote + 1, line.size() - quote - 2));
    table.push_back(cells);
  }
  ASSERT_EQ(table.size(), 3u);
  auto cell = [&](size_t row, const std::string& name) {
    const auto at = std::find(table[0].begin(), table[0].end(), name) - table[0].begin();
    return static_cast<size_t>(at) < table[row].size() ? table[row][at] : std::string("?");
  };
  EXPECT_EQ(cell(1, "status"), "fell");
  EXPECT_EQ(cell(1, "falls"), "1");
  EXPECT_EQ(cell(1, "strides_completed"), std::to_string(completed));
  EXPECT_DOUBLE_EQ(std::stod(cell(1, "fall_time_s")), fall->time_s);
  EXPECT_DOUBLE_EQ(std::stod(cell(1, "thigh_drive_work_per_stride_J")),
                   j["thigh_drive_work_per_stride_J"].get<double>());
  EXPECT_EQ(cell(1, "error"), biomech::describeFailure(*fall));
  EXPECT_EQ(cell(1, "error").rfind("fall at ", 0), 0u) << cell(1, "error");
  EXPECT_EQ(cell(1, "rms_error_deg"), "");
  // The walk that does not fall: falls 0, all its strides, no fall time.
  EXPECT_NE(cell(2, "status"), "fell");
  EXPECT_EQ(cell(2, "falls"), "0");
  EXPECT_EQ(cell(2, "strides_completed"), "3");
  EXPECT_EQ(cell(2, "fall_time_s"), "");
  fs::remove_all(dir);
}

// Uphill the pattern itself carries the body on a flexed knee (Embry 2018's
// model lands at 44 deg at +10 deg and extends): a loaded knee along it is not
// buckling; one that stays flexed while the pattern extends is, from where it is
// 5 deg past the pattern (biomech/walk_contacts.h, kBucklingPastPatternDeg).
TEST(WalkFailures, ALoadedKneeOnItsFlexedUphillPatternIsNotBuckling) {
  Rows r(0.3, 1.9);
  const double bw = r.bw;
  r.contact(0.3, 0.6, 700, 700);
  r.contact(1.0, 1.6, 700, 0.8 * bw);  // stride 1: lands at 40 deg on a pattern landing at 44
  r.kneeRef(1.0, 1.4, 44, 12);         // the pattern extends to 12 deg by 1.4 s
  r.kneeRef(1.4, 1.6, 12, 12);
  r.knee(1.0, 1.4, 40);                // the knee stays at 40 deg
  std::vector<double> onsets;
  auto count = [&]() {
    onsets.clear();
    biomech::contacts::forEachBuckling(r.sc, r.rows, r.w, 0, r.rows.size(), bw,
                                       [&](size_t i) { onsets.push_back(r.rows[i].time_s); });
  };
  count();
  ASSERT_EQ(onsets.size(), 1u);
  // The pattern reaches 35 deg at 1.0 + 0.4 * (44 - 35) / (44 - 12) s; the knee at 40 is 5 past it just after.
  EXPECT_NEAR(onsets[0], 1.0 + 0.4 * 9.0 / 32.0, 2e-3);
  // Following the pattern down (4 deg under it): no buckling at all.
  for (size_t i = r.at(1.0); i < r.at(1.6); ++i) r.rows[i].knee_deg = r.rows[i].knee_ref_deg - 4;
  count();
  EXPECT_TRUE(onsets.empty());
  // On level ground (pattern under 20 deg) the 25 deg threshold rules: 26 deg buckles.
  r.kneeRef(1.0, 1.6, 15, 15);
  r.knee(1.0, 1.6, 10);
  r.knee(1.2, 1.3, 26);
  count();
  ASSERT_EQ(onsets.size(), 1u);
  EXPECT_NEAR(onsets[0], 1.2, 1e-9);
}
