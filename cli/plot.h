// Line plots as PNG and SVG through gnuplot (Debian's gnuplot-nox), run as a
// program. The data and the script are kept beside the pictures, so a user can
// restyle a plot without running anything again.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mrknee::cli {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
};

struct PlotSpec {
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
};

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes BASE.png, BASE.svg, BASE.dat and BASE.gp. Throws PlotError when gnuplot
// is missing or fails.
void plotLines(const PlotSpec& spec, const std::string& base_path);
bool gnuplotAvailable();

}  // namespace mrknee::cli
