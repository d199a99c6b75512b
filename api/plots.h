// The library API's figures for the command line (gnuplot, io/plot.h): a figure
// described by its series (io::PlotSpec, the honest interface, exposed as is),
// and compare's figures of several runs of one scenario.
#pragma once

#include <string>
#include <vector>

#include "api/mrknee.h"
#include "io/plot.h"

namespace mrknee::api {

// BASE.png, .svg, .dat and .gp; io::PlotError when gnuplot fails.
void plotLines(const io::PlotSpec& spec, const std::string& base_path);
// Whether runs draw their plots: off when the environment variable MRKNEE_NO_PLOTS is set (not empty, not 0).
bool runPlotsEnabled();
// compare's figures of the runs, one per name; returns a warning ("" when all were drawn).
std::string writeComparePlots(const std::string& plots_dir, const std::vector<std::string>& names,
                              const std::vector<biomech::Scenario>& scenarios,
                              const std::vector<const biomech::RunResult*>& results);

}  // namespace mrknee::api
