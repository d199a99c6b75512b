// The one table of metrics (io/metric_fields.h): every figure metrics.json has
// at its top level is a column of the sweep's results.csv under the same name
// and with the same number, and every column the table gives is in
// metrics.json. A walking figure written in one place and not the other fails.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "io/metric_fields.h"
#include "io/outputs.h"
#include "studies/sweeps/results.h"

using namespace mrknee;

namespace {
// A run with every part metrics.json writes figures of: the scalar metrics,
// a swing replay's foot with a trip, and a walk of two evaluated strides that
// fell (so the fall's figures are there). Each number is distinct, so that a
// figure read from the wrong member shows.
biomech::RunResult everyPart() {
  biomech::RunResult r;
  r.complete = true;
  const auto& fields = io::metricFields();
  for (size_t i = 0; i < fields.size(); ++i) r.metrics.*fields[i].member = 0.5 + static_cast<double>(i);
  biomech::WalkMetrics w;
  w.min_toe_clearance_mm = 11.5, w.min_toe_clearance_pct = 71, w.min_heel_clearance_mm = 9.25;
  w.trips.push_back({});
  w.heel_struck = true, w.heel_strike_knee_velocity_deg_s = -42.5, w.peak_contact_force_n = 812;
  r.walk = w;
  biomech::WalkSummary g;
  for (int k = 0; k < 2; ++k) {
    biomech::StrideMetrics s;
    s.index = k;
    int n = 0;
    for (const auto& f : biomech::strideFields()) s.*(f.field) = 1.0 + k + 0.01 * ++n;
    s.buckling_events = k, s.trips = 1;
    s.work_j.fill(3.0 + k);
    g.strides.push_back(s);
  }
  g.mean = g.strides[0], g.sd = g.strides[1];
  g.falls = 1, g.strides_completed = 3, g.body_weight_n = 736;
  biomech::FailureEvent fall;
  fall.kind = biomech::FailureKind::Fall;
  fall.time_s = 2.75;
  g.failures.push_back(fall);
  r.gait = g;
  return r;
}
}  // namespace

TEST(MetricTable, EveryFigureOfMetricsJsonIsASweepColumnAndEveryColumnIsInMetricsJson) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;  // no per-cycle section, which would need recorded samples
  const biomech::RunResult r = everyPart();
  const auto j = nlohmann::ordered_json::parse(io::metricsJson(s, r));
  const auto& columns = sweeps::sweepMetricColumns();
  const std::set<std::string> in_columns(columns.begin(), columns.end());
  EXPECT_EQ(in_columns.size(), columns.size()) << "a column twice";

  // metrics.json -> columns: each number or null at the top level, and each
  // list of events (counted), but the per-stride and failure lists.
  const std::set<std::string> not_figures{"strides", "failures"};
  for (const auto& [name, v] : j.items()) {
    if (not_figures.count(name) || !(v.is_number() || v.is_null() || v.is_array())) continue;
    EXPECT_TRUE(in_columns.count(name)) << name << " is in metrics.json but not a column of the sweep";
  }
  // columns -> metrics.json: every column of the table (the sweep adds the bound's and the stroke events).
  for (const std::string& c : io::metricColumns()) EXPECT_TRUE(j.contains(c)) << c << " is a column but not in metrics.json";

  // The sweep's values are metrics.json's numbers (lists counted, null empty).
  const auto values = sweeps::sweepMetricValues(s, r);
  ASSERT_EQ(values.size(), columns.size());
  for (size_t k = 0; k < columns.size(); ++k) {
    const auto it = j.find(columns[k]);
    if (it == j.end() || it->is_null()) {
      EXPECT_FALSE(values[k].has_value()) << columns[k];
    } else if (it->is_array()) {
      EXPECT_EQ(values[k], static_cast<double>(it->size())) << columns[k];
    } else {
      ASSERT_TRUE(values[k].has_value()) << columns[k];
      EXPECT_EQ(*values[k], it->get<double>()) << columns[k];
    }
  }
  // compare's walking columns are numbers of metrics.json too, each once.
  const auto compared = io::compareWalkColumns();
  EXPECT_EQ(std::set<std::string>(compared.begin(), compared.end()).size(), compared.size());
  for (const std::string& c : compared) EXPECT_TRUE(j.contains(c) && j.at(c).is_number()) << c;
  // The walking table's figures by name (compare's columns read them so).
  EXPECT_EQ(io::walkFigure(*r.gait, "fall_time_s"), 2.75);
  EXPECT_EQ(io::walkFigure(*r.gait, "trips"), 1.0);  // the mean stride's: each stride had one
  EXPECT_TRUE(std::isnan(io::walkFigure(*r.gait, "fall_cause")));  // text, not a number
  EXPECT_THROW(io::walkFigure(*r.gait, "no_such_figure"), std::logic_error);
}

TEST(MetricTable, AWalkThatDidNotFallHasNoFallFiguresAndNoneEvaluatedIsNull) {
  biomech::Scenario s;
  s.mode = biomech::Mode::Walk;
  biomech::RunResult r;
  r.complete = true;
  r.gait = biomech::WalkSummary{};  // no stride evaluated, no fall
  const auto j = nlohmann::ordered_json::parse(io::metricsJson(s, r));
  EXPECT_FALSE(j.contains("fall_time_s"));
  EXPECT_FALSE(j.contains("fall_cause"));
  EXPECT_TRUE(j.at("grf_vertical_peak_bw").is_null());
  EXPECT_TRUE(j.at("min_toe_clearance_mm").is_null());
  EXPECT_EQ(j.at("strides_evaluated").get<int>(), 0);
}
