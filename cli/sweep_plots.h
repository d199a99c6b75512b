// DIR/plots/<metric>_vs_<key>.png/.svg: a few headline metrics against each
// numeric swept key, one line per value of the other key when there are two.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cli/sweep_results.h"

namespace mrknee::cli {

// Returns a warning ("" when all went well): a missing gnuplot is not a failure.
std::string writeSweepPlots(const std::string& plots_dir, const std::vector<std::string>& keys,
                            const std::map<size_t, ConditionRecord>& rows);

}  // namespace mrknee::cli
