// DIR/plots/<metric>_vs_<key>.png/.svg: a few headline metrics against each
// numeric swept key that varies. A grid draws lines (one per value of the other
// key when there are two); a list (unordered variants) and a Monte Carlo draw
// points. Titles and axes in words, from the scenario key table's help text.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "studies/sweeps/results.h"

namespace mrknee::sweeps {

// Returns a warning ("" when all went well): a missing gnuplot is not a failure.
// mode: the sweep's grid | list | random.
std::string writeSweepPlots(const std::string& plots_dir, const std::vector<std::string>& keys,
                            const std::map<size_t, ConditionRecord>& rows, const std::string& mode = "grid");

// A swept key in words with its unit ("sample rate (Hz)"): its help text up to
// the first ';', or the key itself when the table has none.
std::string keyInWords(const std::string& key);
// A headline metric in words with its unit.
std::string metricInWords(const std::string& metric);

}  // namespace mrknee::sweeps
