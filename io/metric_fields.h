// The one table of a run's scalar metrics (biomech::Metrics) and their names
// in the files: metrics.json writes them in this order, the sweep's
// results.csv has them as columns, compare and bound select theirs from it by
// name. A metric added to biomech::Metrics gets its name here, once.
#pragma once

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

}  // namespace mrknee::io
