// The pictures of a run (DIR/plots/ of `mrknee simulate`) and of a comparison
// (DIR/plots/ of `mrknee compare`), PNG and SVG, drawn by one gnuplot process
// from the run's samples (the values of timeseries.csv). A missing or failing
// gnuplot is a warning, never a failure of the run.
#pragma once

#include <string>
#include <vector>

#include "biomech/run.h"

namespace mrknee::io {

struct PlotFigure {
  std::string name;   // NAME.png and NAME.svg
  int width, height;  // pixels of the PNG
  std::string what;   // what it shows
};

// knee_angle, knee_error, coil_current, damper; walking (timeseries with the
// ground reaction) adds ground_reaction.
std::vector<PlotFigure> runPlotFigures(bool walk);
// Writes plots_dir/<figure>.png/.svg, run_plots.dat and run_plots.gp. Returns a
// warning ("" when all went well); throws nothing.
std::string writeRunPlots(const std::string& plots_dir, const biomech::Scenario& s, const biomech::RunResult& r);

// knee_angle and knee_error, one line per controller (the mean over the evaluated cycles);
// walking adds ground_reaction (the vertical reaction in body weights against gait percent).
std::vector<PlotFigure> comparePlotFigures(bool walk = false);
std::string writeComparePlots(const std::string& plots_dir, const std::vector<std::string>& names,
                              const std::vector<biomech::Scenario>& scenarios,
                              const std::vector<const biomech::RunResult*>& results);

// Off when the environment variable MRKNEE_NO_PLOTS is set (not empty, not 0).
bool runPlotsEnabled();

}  // namespace mrknee::io
