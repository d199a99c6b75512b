// The one table of a run's metrics and their names in the files: metrics.json
// writes them in this order, the sweep's results.csv has them as columns,
// compare and bound select theirs from it by name. A metric added to the run
// gets its name here, once.
//
// Three parts: the scalar metrics of every complete run (biomech::Metrics), the
// figures of a swing replay's foot (biomech::WalkMetrics), and the headline
// figures of whole-cycle walking (biomech::WalkSummary; each stride's own are
// biomech::strideFields(), metrics.json's strides and their mean and SD).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biomech/run.h"

namespace mrknee::io {

struct MetricField {
  const char* name;                  // as in metrics.json (unit in the name, README "A run directory")
  double biomech::Metrics::*member;  // where the run keeps it
};

// In metrics.json's order.
const std::vector<MetricField>& metricFields();
// The field of that name; std::logic_error for a name the table does not have
// (a programming error: the lists that select from the table are fixed).
const MetricField& metricField(const std::string& name);

// A figure of metrics.json's top level computed from a part of the run (S: the
// swing replay's biomech::WalkMetrics or the walk's biomech::WalkSummary).
template <class S>
struct FigureField {
  const char* name;
  // Its value in metrics.json: a number, null (no stride evaluated, or not
  // finite), text, a list of events; a discarded value when the run does not
  // have it (the fall's figures of a walk that did not fall): then it is absent.
  using Value = std::function<nlohmann::ordered_json(const S&)>;
  Value value;
  // A column of the sweep's results.csv (a list: its count). Off for text, and
  // for a name the other part has a column of already.
  bool column = true;
  // Its place among compare's walking columns (compare.csv, 1 first); 0: not one.
  int compare_column = 0;
};
using SwingFigureField = FigureField<biomech::WalkMetrics>;
using WalkFigureField = FigureField<biomech::WalkSummary>;

// A swing replay's foot (mode swing), in metrics.json's order.
const std::vector<SwingFigureField>& swingFigureFields();
// Whole-cycle walking (mode walk), in metrics.json's order (after the swing's).
const std::vector<WalkFigureField>& walkFigureFields();
// The walking figure of that name; std::logic_error for a name the table does not have.
const WalkFigureField& walkFigureField(const std::string& name);

// The figure as a number: NaN where metrics.json has null (or absent).
double walkFigure(const biomech::WalkSummary& g, const std::string& name);

// compare's walking columns (compare.csv of whole-cycle walks), in their order.
std::vector<std::string> compareWalkColumns();

// The metric columns of the sweep's results.csv the tables give, in order:
// evaluated_cycles, the scalar metrics, the swing's and the walk's figures.
std::vector<std::string> metricColumns();

}  // namespace mrknee::io
