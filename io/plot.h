// Line plots as PNG and SVG through gnuplot (Debian's gnuplot-nox), run as a
// program. The data and the script are kept beside the pictures, so a user can
// restyle a plot without running anything again.
//
// Every figure uses one palette (plotPalette: Okabe-Ito without its yellow, then
// black), text as written (no gnuplot markup: an underscore is an underscore),
// and its legend inside the plot area. gnuplot is the program named by the
// environment variable MRKNEE_GNUPLOT, else `gnuplot` on the PATH.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace mrknee::io {

enum class PlotStyle { Lines, LinesPoints, Points };

struct PlotSeries {
  PlotSeries() = default;
  PlotSeries(std::string l, std::vector<double> xs, std::vector<double> ys, int c = -1, int d = 0)
      : label(std::move(l)), x(std::move(xs)), y(std::move(ys)), color(c), dash(d) {}
  std::string label;
  std::vector<double> x, y;
  int color = -1;  // index into plotPalette(); -1: by the series' position
  int dash = 0;    // gnuplot dash type (1 solid, 2 dashed, ...); 0: by the series' position
};

struct PlotSpec {
  PlotSpec() = default;
  PlotSpec(std::string t, std::string xl, std::string yl, std::vector<PlotSeries> s = {})
      : title(std::move(t)), xlabel(std::move(xl)), ylabel(std::move(yl)), series(std::move(s)) {}
  std::string title, xlabel, ylabel;
  std::vector<PlotSeries> series;
  PlotStyle style = PlotStyle::LinesPoints;
  std::string caption;  // a note under the plot ("" for none)
  int width = 900, height = 600;
};

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The colours of every figure, distinct and dark enough on white ("#RRGGBB").
const std::vector<std::string>& plotPalette();
// gnuplot commands every script starts with: the palette as line types 1..N,
// plain text, a grid and the legend's box.
std::string gnuplotPreamble();
// A gnuplot string literal.
std::string gnuplotQuote(const std::string& s);
// The gnuplot program (MRKNEE_GNUPLOT or "gnuplot").
std::string gnuplotProgram();
bool gnuplotAvailable();
// Why there are no plots when gnuplotAvailable() is false.
std::string gnuplotMissingMessage();

// Writes the script to script_path and runs gnuplot on it. The script writes each
// of `outputs` under the name OUTPUT.tmp (use gnuplotTemp); when gnuplot succeeds
// they are renamed into place, so a picture is whole or absent. Throws PlotError
// when gnuplot is missing or fails (its messages are in log_path).
void runGnuplot(const std::string& script_path, const std::string& script, const std::vector<std::string>& outputs,
                const std::string& log_path);
inline std::string gnuplotTemp(const std::string& output) { return output + ".tmp"; }

// Writes BASE.png, BASE.svg, BASE.dat and BASE.gp. Throws PlotError when gnuplot
// is missing or fails.
void plotLines(const PlotSpec& spec, const std::string& base_path);

}  // namespace mrknee::io
