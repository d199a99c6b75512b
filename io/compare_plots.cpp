// compare's figures (io/run_plots.h): each controller's mean evaluated cycle
// beside the others', the reference and the seed's checkpoints.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "io/outputs.h"
#include "io/plot.h"
#include "io/run_plot_parts.h"
#include "io/run_plots.h"

namespace mrknee::io {

namespace fs = std::filesystem;
using namespace plot_parts;

std::vector<PlotFigure> comparePlotFigures(bool walk) {
  std::vector<PlotFigure> f{
      {"knee_angle", 1000, 650, "knee angle of each controller (mean of the evaluated cycles) and the reference"},
      {"knee_error", 1000, 650, "knee error of each controller (mean of the evaluated cycles), the seed's checkpoints"}};
  if (walk)
    f.push_back({"ground_reaction", 1000, 650,
                 "vertical ground reaction on the prosthetic foot of each controller (mean of the evaluated strides)"});
  return f;
}

std::string writeComparePlots(const std::string& plots_dir, const std::vector<std::string>& names,
                              const std::vector<biomech::Scenario>& scenarios,
                              const std::vector<const biomech::RunResult*>& results) {
  try {
    if (!gnuplotAvailable())
      return gnuplotMissingMessage();
    fs::create_directories(plots_dir);
    const std::string dat = "compare_plots.dat";
    std::string data = header();
    std::vector<std::pair<std::string, size_t>> lines;  // label, cycles
    const bool walk = std::any_of(results.begin(), results.end(), [](const biomech::RunResult* r) { return !r->walk_rows.empty(); });
    for (size_t i = 0; i < names.size() && i < results.size() && i < scenarios.size(); ++i) {
      const auto cycles = evaluatedCycles(scenarios[i], *results[i]);
      if (cycles.empty()) continue;
      appendCycle(data, meanCycle(cycles), names[i] + ": the mean of its evaluated cycles", walk);
      lines.push_back({names[i] + (results[i]->complete ? "" : " (failed)"), cycles.size()});
    }
    if (lines.empty()) return "";
    writeFileAtomically((fs::path(plots_dir) / dat).string(), data);
    const biomech::Scenario& s = scenarios.front();
    const size_t n = lines.front().second;
    const char* unit = walk ? "stride" : "cycle";  // a walk's cycles are its strides
    const std::string cyc = n == 1 ? fmt::format("the evaluated {} (the last of {})", unit, s.sim.cycles)
                                   : fmt::format("mean of the {} evaluated {}s (of {}) per controller", n, unit, s.sim.cycles);
    const auto figures = comparePlotFigures(walk);
    auto series = [&](int column, const std::string& suffix) {
      std::string p;
      for (size_t i = 0; i < lines.size(); ++i)
        p += fmt::format("{}{} index {} using 1:{} with lines lt {} dt {} lw 2.5 title {}", i ? ", \\\n  " : "", q(dat), i,
                         column, i % 6 + 1, i / 6 + 1, q(lines[i].first + suffix));
      return p;
    };
    const std::string title_tail = fmt::format("{} ({} mode); {}", s.name, biomech::modeName(s.mode), cyc);
    std::string knee = fmt::format("set title {}\n", q("Knee angle under each controller, and the reference\n" + title_tail));
    knee += "set xlabel \"gait cycle (%, 0 = heel strike of the reference)\"\nset ylabel \"knee flexion (deg)\"\n"
            "set xrange [0:100]\nset xtics 10\nset key top left\nset offsets 0, 0, graph 0.22, 0\n";
    knee += "plot " + series(2, "") +
            fmt::format(", \\\n  {} index 0 using 1:3 with lines lt {} dt 2 lw 2 title {}\n", q(dat), kBlack,
                        q("reference (" + gaitLabel(s) + ")"));
    std::string err = fmt::format("set title {}\n", q("Knee tracking error (knee angle minus reference) under each "
                                                       "controller\n" + title_tail));
    err += "set xlabel \"gait cycle (%, 0 = heel strike of the reference)\"\n"
           "set ylabel \"knee error (deg, + = more flexed than the reference)\"\n"
           "set xrange [0:100]\nset xtics 10\nset xzeroaxis lt -1 lw 1\nset key top left\nset offsets 0, 0, graph 0.30, 0\n";
    err += checkpointLines() + seedBlock();
    // The seed's marks in black here: the controllers take the colours.
    err += "plot " + series(4, "") + ", \\\n  " + seedClauses(kBlack) + "\n";
    Script sc;
    sc.text = header();
    sc.figure(plots_dir, figureNamed(figures, "knee_angle"), knee);
    sc.figure(plots_dir, figureNamed(figures, "knee_error"), err);
    if (walk) {
      const double bw = results.front()->gait ? results.front()->gait->body_weight_n : 0;
      std::string grf = fmt::format("set title {}\n", q("Vertical ground reaction on the prosthetic foot under each "
                                                          "controller\n" + title_tail));
      grf += "set xlabel \"gait cycle (%, 0 = heel strike of the reference)\"\n";
      grf += "set ylabel " + q(fmt::format("vertical ground reaction (body weights, 1 BW = {:.0f} N)", bw)) + "\n";
      grf += "set xrange [0:100]\nset xtics 10\nset xzeroaxis lt -1 lw 1\nset key top right\nset offsets 0, 0, graph 0.22, 0\n";
      grf += "plot " + series(5, "") + "\n";
      sc.figure(plots_dir, figureNamed(figures, "ground_reaction"), grf);
    }
    return runGnuplotCatching(plots_dir, sc, "compare_plots");
  } catch (const std::exception& e) {
    return std::string("plots: ") + e.what();
  }
}

}  // namespace mrknee::io
