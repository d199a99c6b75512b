// What the run's figures and compare's share (io/run_plots.cpp, io/compare_plots.cpp):
// the evaluated cycles of a run as plot data, the seed's checkpoints, the
// gnuplot script of PNG and SVG pictures. Internal to io/.
#pragma once

#include <string>
#include <vector>

#include "biomech/run.h"
#include "io/run_plots.h"

namespace mrknee::io::plot_parts {

// Palette indices (plotPalette) and gnuplot line types (index + 1).
inline constexpr int kBlue = 1, kVermillion = 2, kGreen = 3, kPurple = 4, kSky = 6, kBlack = 7;
inline constexpr double kSeedPct[] = {14, 62, 77}, kSeedErr[] = {-4.7, 9.4, -3.8};  // Zuo et al. 2021, Fig. 21

struct CyclePoint {
  double pct, knee, ref, err;  // pct NaN: a gap (no samples there)
  double grf_bw = 0;           // walking: the vertical ground reaction, body weights (0 elsewhere)
};
using Cycle = std::vector<CyclePoint>;

std::string q(const std::string& s);  // gnuplotQuote
double cycleSeconds(const biomech::Scenario& s);
// Two samples further apart than this are not joined by a line (swing replays).
double gapSeconds(const biomech::Scenario& s);
// The evaluated cycles (biomech/metrics.cpp: the last sim.eval_cycles of
// sim.cycles), each from its 0 % to its 100 % of gait percent.
std::vector<Cycle> evaluatedCycles(const biomech::Scenario& s, const biomech::RunResult& r);
// The mean of the cycles on a grid of 0.1 %; a grid point no cycle covers is a gap.
Cycle meanCycle(const std::vector<Cycle>& cycles);
// A cycle as a datablock of the .dat file; with_grf (a comparison of walks): a
// fifth column, the vertical ground reaction in body weights.
void appendCycle(std::string& data, const Cycle& c, const std::string& comment, bool with_grf = false);

// A figure drawn twice, as PNG and as SVG, from one body of gnuplot commands.
struct Script {
  std::string text;
  std::vector<std::string> outputs;
  void figure(const std::string& dir, const PlotFigure& f, const std::string& body);
};

const PlotFigure& figureNamed(const std::vector<PlotFigure>& fs, const std::string& name);
// The seed's checkpoints (Zuo et al. 2021, Fig. 21): a datablock, the vertical
// lines at their gait percents, and the plot clauses marking them in line type lt.
std::string seedBlock();
std::string checkpointLines();
std::string seedClauses(int lt);
std::string gaitLabel(const biomech::Scenario& s);
// Runs the script as DIR/STEM.gp: "" or what went wrong.
std::string runGnuplotCatching(const std::string& dir, Script& sc, const std::string& stem);
// The first lines of every .gp and .dat file.
std::string header();

}  // namespace mrknee::io::plot_parts
