#include "cli/plot.h"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

#include "cli/outputs.h"

namespace mrknee::cli {

namespace {
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}
}  // namespace

bool gnuplotAvailable() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void plotLines(const PlotSpec& spec, const std::string& base) {
  if (!gnuplotAvailable()) throw PlotError("gnuplot is not installed (Debian package gnuplot-nox); no plots were made");
  // One data block per series, separated by two blank lines (gnuplot's `index`).
  std::string data;
  for (const auto& s : spec.series) {
    data += "# " + s.label + "\n";
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) data += fmt::format("{:.9g} {:.9g}\n", s.x[i], s.y[i]);
    data += "\n\n";
  }
  writeFileAtomically(base + ".dat", data);
  std::string plot = "plot ";
  for (size_t i = 0; i < spec.series.size(); ++i)
    plot += fmt::format("{}{} index {} with linespoints title {}", i ? ", " : "", quoted(base + ".dat"), i,
                        quoted(spec.series[i].label));
  std::string script = fmt::format("set title {}\nset xlabel {}\nset ylabel {}\nset grid\nset key outside right\n",
                                   quoted(spec.title), quoted(spec.xlabel), quoted(spec.ylabel));
  script += fmt::format("set terminal pngcairo size 900,600\nset output {}\n{}\n", quoted(base + ".png"), plot);
  script += fmt::format("set terminal svg size 900,600\nset output {}\n{}\n", quoted(base + ".svg"), plot);
  writeFileAtomically(base + ".gp", script);
  const std::string cmd = "gnuplot " + quoted(base + ".gp") + " 2>" + quoted(base + ".gnuplot.log");
  if (std::system(cmd.c_str()) != 0) throw PlotError("gnuplot failed on " + base + ".gp (see " + base + ".gnuplot.log)");
  std::error_code ec;  // an empty log says nothing
  if (std::filesystem::exists(base + ".gnuplot.log") && std::filesystem::file_size(base + ".gnuplot.log", ec) == 0)
    std::filesystem::remove(base + ".gnuplot.log", ec);
}

}  // namespace mrknee::cli
