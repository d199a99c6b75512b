#include "io/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "io/outputs.h"

namespace mrknee::io {

namespace fs = std::filesystem;

const std::vector<std::string>& plotPalette() {
  // Okabe & Ito (2008), colour-blind safe, without the yellow (#F0E442) that is
  // too pale on white; black last.
  static const std::vector<std::string> p{"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
  return p;
}

std::string gnuplotQuote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    if (c == '\n') {
      q += "\\n";
      continue;
    }
    q += c;
  }
  return q + "\"";
}

std::string gnuplotPreamble() {
  std::string s = "set encoding utf8\nset termoption noenhanced\n";
  const auto& p = plotPalette();
  for (size_t i = 0; i < p.size(); ++i)
    s += fmt::format("set linetype {} lc rgb \"{}\" lw 2 pt 7 ps 0.7\n", i + 1, p[i]);
  s += fmt::format("set linetype cycle {}\n", p.size());
  s += "set grid lc rgb \"#D0D0D0\" lw 1\nset key inside top right Left reverse box opaque samplen 2.5 spacing 1.1 font \",10\"\n";
  return s;
}

std::string gnuplotProgram() {
  const char* env = std::getenv("MRKNEE_GNUPLOT");
  return env && *env ? env : "gnuplot";
}

bool gnuplotAvailable() {
  const std::string cmd = "command -v " + gnuplotQuote(gnuplotProgram()) + " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

std::string gnuplotMissingMessage() {
  const char* env = std::getenv("MRKNEE_GNUPLOT");
  if (env && *env) return std::string("MRKNEE_GNUPLOT=") + env + ": no such program; no plots were made";
  return "gnuplot is not installed (Debian package gnuplot-nox); no plots were made";
}

void runGnuplot(const std::string& script_path, const std::string& script, const std::vector<std::string>& outputs,
                const std::string& log_path) {
  if (!gnuplotAvailable()) throw PlotError(gnuplotMissingMessage());
  writeFileAtomically(script_path, script);
  std::error_code ec;
  for (const auto& o : outputs) fs::remove(gnuplotTemp(o), ec);
  // Run in the script's directory: the script names its files relative to it,
  // so it still works once a run directory has been renamed into place.
  const fs::path gp(script_path);
  const std::string cmd = "cd " + gnuplotQuote(gp.has_parent_path() ? gp.parent_path().string() : ".") + " && " +
                          gnuplotQuote(gnuplotProgram()) + " " + gnuplotQuote(gp.filename().string()) +
                          " >/dev/null 2>" + gnuplotQuote(fs::absolute(log_path).string());
  const int rc = std::system(cmd.c_str());
  bool whole = rc == 0;
  for (const auto& o : outputs) whole = whole && fs::exists(gnuplotTemp(o)) && fs::file_size(gnuplotTemp(o), ec) > 0;
  if (!whole) {
    for (const auto& o : outputs) fs::remove(gnuplotTemp(o), ec);
    throw PlotError("gnuplot failed on " + script_path + " (see " + log_path + "); no plots were made");
  }
  for (const auto& o : outputs) fs::rename(gnuplotTemp(o), o);
  // An empty log says nothing.
  if (fs::exists(log_path) && fs::file_size(log_path, ec) == 0) fs::remove(log_path, ec);
}

void plotLines(const PlotSpec& spec, const std::string& base) {
  // One data block per series, separated by two blank lines (gnuplot's `index`).
  std::string data;
  for (const auto& s : spec.series) {
    data += "# " + s.label + "\n";
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) data += fmt::format("{:.9g} {:.9g}\n", s.x[i], s.y[i]);
    data += "\n\n";
  }
  const size_t ncolors = plotPalette().size();
  const std::string name = fs::path(base).filename().string();  // the script runs in its directory
  const char* with = spec.style == PlotStyle::Lines ? "lines" : spec.style == PlotStyle::Points ? "points" : "linespoints";
  std::string plot = "plot ";
  for (size_t i = 0; i < spec.series.size(); ++i) {
    const auto& s = spec.series[i];
    // Past the palette, the colours repeat with another dash: no two series look alike.
    const size_t color = s.color >= 0 ? static_cast<size_t>(s.color) % ncolors : i % ncolors;
    const int dash = s.dash > 0 ? s.dash : static_cast<int>(i / ncolors) + 1;
    // Points past the palette take another shape (filled circle, square, triangle, ...).
    const std::string points =
        spec.style == PlotStyle::Points ? fmt::format(" pt {} ps 1.3", 7 + 2 * (i / ncolors) % 8) : "";
    plot += fmt::format("{}{} index {} with {} lt {} dt {}{} title {}", i ? ", \\\n     " : "", gnuplotQuote(name + ".dat"),
                        i, with, color + 1, dash, points, gnuplotQuote(s.label));
  }
  std::string script = gnuplotPreamble();
  script += fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", gnuplotQuote(spec.title),
                        gnuplotQuote(spec.xlabel), gnuplotQuote(spec.ylabel));
  // Room above the data for the legend (inside the plot area, over the top of the range).
  const double key_fraction = std::min(0.6, 0.045 * static_cast<double>(spec.series.size()) + 0.04);
  // Points are kept off the left and right edges.
  const double side = spec.style == PlotStyle::Points ? 0.05 : 0.0;
  script += fmt::format("set offsets graph {1}, graph {1}, graph {0:.3f}, 0\n", key_fraction / (1 - key_fraction), side);
  if (!spec.caption.empty())
    script += fmt::format("set bmargin 7\nset label 1 {} at screen 0.02, screen 0.06 left font \",9\"\n",
                          gnuplotQuote(spec.caption));
  const std::string png = base + ".png", svg = base + ".svg";
  script += fmt::format("set terminal pngcairo noenhanced size {},{} font \",11\"\nset output {}\n{}\n", spec.width, spec.height,
                        gnuplotQuote(gnuplotTemp(name + ".png")), plot);
  script += fmt::format("set terminal svg noenhanced size {},{} dynamic font \",11\"\nset output {}\n{}\nunset output\n", spec.width,
                        spec.height, gnuplotQuote(gnuplotTemp(name + ".svg")), plot);
  writeFileAtomically(base + ".dat", data);
  runGnuplot(base + ".gp", script, {png, svg}, base + ".gnuplot.log");
}

}  // namespace mrknee::io
