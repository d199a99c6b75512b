#include "io/run_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/outputs.h"
#include "io/plot.h"
#include "io/run_plot_parts.h"

namespace mrknee::io {

namespace fs = std::filesystem;
using namespace plot_parts;

namespace {

// What commanded the run: the scenario's controller, or what RunResult::law_label names (the bound's schedule).
std::string runLabel(const biomech::Scenario& s, const biomech::RunResult& r) {
  const std::string law = r.law_label.empty() ? s.controller.type + " controller" : r.law_label;
  return fmt::format("{} ({} mode, {})", s.name, biomech::modeName(s.mode), law);
}
std::string cyclesLabel(size_t n, const biomech::RunResult& r, const biomech::Scenario& s) {
  const double T = cycleSeconds(s);
  const double a = biomech::evaluationWindow(s).first_cycle * T, b = s.sim.cycles * T;
  (void)r;
  return fmt::format("{} evaluated cycle{} of {}, t = {:.3g} to {:.3g} s", n, n == 1 ? "" : "s", s.sim.cycles, a, b);
}

// One column against gait percent: each evaluated cycle thin (blocks 2...), their
// mean thick (block 1), as the start of a plot command's list.
std::string cycleCurves(const std::string& dat, size_t n, int column, const std::string& what) {
  std::string b;
  if (n > 1)
    for (size_t k = 0; k < n; ++k)
      b += fmt::format("{} index {} using 1:{} with lines lt {} lw 1 {}, \\\n  ", q(dat), 2 + k, column, kSky,
                       k ? "notitle" : "title " + q(fmt::format("{}, each evaluated cycle ({})", what, n)));
  return b + fmt::format("{} index 1 using 1:{} with lines lt {} lw 3 title {}, \\\n  ", q(dat), column, kBlue,
                         q(n > 1 ? fmt::format("{}, mean of the {} cycles", what, n) : what));
}

std::string knee_body(const std::string& dat, const std::vector<Cycle>& cycles, const biomech::Scenario& s,
                      const biomech::RunResult& r) {
  const size_t n = cycles.size();
  std::string b = fmt::format("set title {}\n", q("Knee angle and its reference over the gait cycle\n" + runLabel(s, r) +
                                                    "; " + cyclesLabel(n, r, s)));
  b += "set xlabel \"gait cycle (%, 0 = heel strike of the reference)\"\nset ylabel \"knee flexion (deg)\"\n";
  b += "set xrange [0:100]\nset xtics 10\nset key top left\nset offsets 0, 0, graph 0.22, 0\n";
  b += "plot " + cycleCurves(dat, n, 2, "knee angle");
  b += fmt::format("{} index 1 using 1:3 with lines lt {} dt 2 lw 2 title {}\n", q(dat), kBlack,
                   q("reference (" + gaitLabel(s) + ")"));
  return b;
}

std::string error_body(const std::string& dat, const std::vector<Cycle>& cycles, const biomech::Scenario& s,
                       const biomech::RunResult& r) {
  const size_t n = cycles.size();
  std::string b = fmt::format("set title {}\n", q("Knee tracking error (knee angle minus reference) over the gait cycle\n" +
                                                    runLabel(s, r) + "; " + cyclesLabel(n, r, s)));
  b += "set xlabel \"gait cycle (%, 0 = heel strike of the reference)\"\n"
       "set ylabel \"knee error (deg, + = more flexed than the reference)\"\n";
  b += "set xrange [0:100]\nset xtics 10\nset xzeroaxis lt -1 lw 1\nset key top left\nset offsets 0, 0, graph 0.30, 0\n";
  b += checkpointLines() + seedBlock();
  if (r.complete) {
    const auto& m = r.metrics;
    b += fmt::format("$run << EOD\n14 {}\n62 {}\n77 {}\nEOD\n", m.error_at_14pct_deg, m.error_at_62pct_deg,
                     m.error_at_77pct_deg);
  }
  b += "plot " + cycleCurves(dat, n, 4, "error");
  if (r.complete)
    b += fmt::format("$run using 1:2 with points lt {} pt 5 ps 1.4 title \"this run at 14, 62 and 77 % "
                     "(metrics.json error_at_*)\", \\\n  ",
                     kGreen);
  b += seedClauses(kVermillion) + "\n";
  return b;
}

// Figures against time show the whole run up to kWholeRunCycles cycles, else
// the last kLastCycles (a dozen strides of a 1 kHz current are a solid band).
constexpr int kWholeRunCycles = 4, kLastCycles = 3;
double shownFrom(const biomech::Scenario& s) {
  return s.sim.cycles <= kWholeRunCycles ? 0.0 : (s.sim.cycles - kLastCycles) * cycleSeconds(s);
}
std::string shownSpan(const biomech::Scenario& s) {
  return s.sim.cycles <= kWholeRunCycles ? "over the whole run"
                                         : fmt::format("over the last {} of {} cycles", kLastCycles, s.sim.cycles);
}

// What the shade means (none when every cycle shown is evaluated), and what the
// cycles before it are: the run settling from its initial state, which the
// metrics leave out (biomech/metrics.cpp; for a bound, the schedule that
// brings the knee onto its periodic orbit, whose error the cost does not count).
std::string evalNote(const biomech::Scenario& s) {
  const double a = biomech::evaluationWindow(s).first_cycle * cycleSeconds(s);
  if (a <= shownFrom(s)) return "; every cycle shown is evaluated";
  return fmt::format("; shaded: the evaluated cycle{}; before, the run settles (not evaluated)",
                     s.sim.eval_cycles == 1 ? "" : "s");
}

// The time axis (what shownFrom says) and the evaluated cycles shaded.
std::string evalWindow(const biomech::Scenario& s) {
  const double T = cycleSeconds(s), from = shownFrom(s), end = s.sim.cycles * T;
  const double a = std::max(from, biomech::evaluationWindow(s).first_cycle * T);
  std::string w = from > 0 ? fmt::format("set xrange [{}:{}]\n", from, end) : "";
  if (a <= from) return w;  // all of it evaluated: no shade
  return w + fmt::format("set object 1 rect from {}, graph 0 to {}, graph 1 behind fc rgb \"#E8E8E8\" fs solid 1.0 noborder\n",
                         a, end);
}

std::string current_body(const std::string& dat, const biomech::Scenario& s, const biomech::RunResult& r) {
  std::string b = fmt::format("set title {}\n", q("Coil current, commanded and actual, " + shownSpan(s) + "\n" + runLabel(s, r) +
                                                    evalNote(s)));
  b += "set xlabel \"time (s)\"\nset ylabel \"coil current (A)\"\nset key top left\nset offsets 0, 0, graph 0.22, 0\n";
  b += evalWindow(s);
  b += fmt::format("set yrange [{}:{}]\n", -0.05 * s.damper.i_max_a, 1.2 * s.damper.i_max_a);
  b += fmt::format("set arrow 1 from graph 0, first {0} to graph 1, first {0} nohead dt 2 lc rgb \"#000000\" lw 1\n"
                   "set label 2 \"current limit {0:g} A\" at graph 0.99, first {0} offset 0,0.6 right\n",
                   s.damper.i_max_a);
  b += fmt::format(
      "plot {0} index 0 using 1:5 with steps lt {1} lw 1.5 title \"commanded current (controller output)\", \\\n"
      "  {0} index 0 using 1:6 with lines lt {2} lw 1.5 title \"actual current (coil)\"\n",
      q(dat), kVermillion, kBlue);
  return b;
}

std::string damper_body(const std::string& dat, const biomech::Scenario& s, const biomech::RunResult& r) {
  std::string b = "set multiplot layout 2,1 title " +
                  q("Damper force and damper length " + shownSpan(s) + "\n" + runLabel(s, r) + evalNote(s)) +
                  "\n";
  b += evalWindow(s);
  b += "set key top left\nset offsets 0, 0, graph 0.22, 0\nset lmargin 12\nset format x \"\"\nset xlabel \"\"\n";
  b += "set ylabel \"damper force (N)\"\nset xzeroaxis lt -1 lw 1\n";
  b += fmt::format("plot {} index 0 using 1:8 with lines lt {} lw 1.5 title \"damper force\"\n", q(dat), kBlue);
  b += "unset xzeroaxis\nset format x \"% h\"\nset xlabel \"time (s)\"\nset ylabel \"damper length (mm)\"\n";
  const double lo = s.damper.length_min_m * 1e3, hi = s.damper.length_max_m * 1e3;
  b += fmt::format("set arrow 1 from graph 0, first {0} to graph 1, first {0} nohead dt 2 lc rgb \"#000000\" lw 1\n"
                   "set arrow 2 from graph 0, first {1} to graph 1, first {1} nohead dt 2 lc rgb \"#000000\" lw 1\n",
                   lo, hi);
  b += fmt::format("set yrange [{}:{}]\n", lo - 0.08 * (hi - lo), hi + 0.25 * (hi - lo));
  b += fmt::format("plot {} index 0 using 1:7 with lines lt {} lw 1.5 title \"damper length\", \\\n"
                   "  1/0 with lines lt {} dt 2 lw 1 title \"stroke limits ({:g} and {:g} mm)\"\n",
                   q(dat), kGreen, kBlack, lo, hi);
  b += "unset multiplot\n";
  return b;
}

std::string ground_body(const std::string& dat, const biomech::Scenario& s, const biomech::RunResult& r) {
  const double bw = r.gait ? r.gait->body_weight_n : 0;
  const bool in_bw = bw > 0;
  const std::string unit = in_bw ? fmt::format("body weights, 1 BW = {:.0f} N", bw) : "N";
  const std::string scale = in_bw ? fmt::format("/{:.9g}", bw) : "";
  std::string b = "set multiplot layout 2,1 title " +
                  q("Ground reaction on the prosthetic foot and toe clearance " + shownSpan(s) + "\n" + runLabel(s, r) + evalNote(s)) +
                  "\n";
  b += evalWindow(s);
  b += "set key top left\nset offsets 0, 0, graph 0.22, 0\nset lmargin 12\nset format x \"\"\nset xlabel \"\"\nset xzeroaxis lt -1 lw 1\n";
  b += "set ylabel " + q("ground reaction (" + unit + ")") + "\n";
  b += fmt::format("plot {0} index 0 using 1:($9{1}) with lines lt {2} lw 1.5 title \"vertical\", \\\n"
                   "  {0} index 0 using 1:($10{1}) with lines lt {3} lw 1.5 title \"fore-aft (+ forward)\"\n",
                   q(dat), scale, kBlue, kVermillion);
  b += "set format x \"% h\"\nset xlabel \"time (s)\"\nset ylabel \"toe clearance (mm)\"\n";
  b += fmt::format("plot {} index 0 using 1:11 with lines lt {} lw 1.5 title \"toe clearance above the ground "
                   "(below 0: in contact)\"\n",
                   q(dat), kPurple);
  b += "unset multiplot\n";
  return b;
}

std::string timeSeriesBlock(const biomech::Scenario& s, const biomech::RunResult& r, bool walk) {
  std::string data = "# the whole run, one row per controller sample (timeseries.csv)\n"
                     "# time_s knee_deg knee_ref_deg error_deg current_cmd_A current_A damper_length_mm damper_force_N";
  data += walk ? " grf_y_N grf_x_N toe_clearance_mm\n" : "\n";
  auto back = std::back_inserter(data);
  const double gap = gapSeconds(s);
  for (size_t i = 0; i < r.rows.size(); ++i) {
    const auto& x = r.rows[i];
    if (i && x.time_s - r.rows[i - 1].time_s > gap) data += "\n";
    fmt::format_to(back, "{:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}", x.time_s, x.knee_deg, x.knee_ref_deg,
                   x.error_deg, x.current_cmd_a, x.current_a, x.damper_length_mm, x.damper_force_n);
    if (walk) {
      const auto& w = r.walk_rows[std::min(i, r.walk_rows.size() - 1)];
      fmt::format_to(back, " {:.3f} {:.3f} {:.3f}", w.grf_y_n, w.grf_x_n, w.toe_gap_m * 1e3);
    }
    data += '\n';
  }
  return data + "\n\n";
}

}  // namespace

bool runPlotsEnabled() {
  const char* env = std::getenv("MRKNEE_NO_PLOTS");
  return !(env && *env && std::string(env) != "0");
}

std::vector<PlotFigure> runPlotFigures(bool walk) {
  std::vector<PlotFigure> f{
      {"knee_angle", 1000, 650, "knee angle and its reference against gait percent, the evaluated cycles"},
      {"knee_error", 1000, 650, "knee error against gait percent, with the seed's checkpoints"},
      {"coil_current", 1000, 600, "coil current, commanded and actual, against time"},
      {"damper", 1000, 800, "damper force and damper length against time"},
  };
  if (walk) f.push_back({"ground_reaction", 1000, 800, "ground reaction (vertical, fore-aft) and toe clearance against time"});
  return f;
}

std::string writeRunPlots(const std::string& plots_dir, const biomech::Scenario& input, const biomech::RunResult& r) {
  try {
    if (!gnuplotAvailable())
      return gnuplotMissingMessage();
    if (r.rows.empty()) return "";
    const biomech::Scenario s = input.sim.cycles > 0 ? input : biomech::resolveDefaults(input);
    const bool walk = !r.walk_rows.empty();
    const auto figures = runPlotFigures(walk);
    fs::create_directories(plots_dir);
    const std::string dat = "run_plots.dat";
    const auto cycles = evaluatedCycles(s, r);
    // A failed run's figures against time end where its recording does.
    biomech::Scenario shown = s;
    if (!r.complete) {
      const int recorded = static_cast<int>(std::ceil(r.rows.back().time_s / cycleSeconds(s) - 1e-9));
      shown.sim.cycles = std::clamp(recorded, 1, s.sim.cycles);
      shown.sim.eval_cycles = std::min(s.sim.eval_cycles, shown.sim.cycles);
    }
    std::string data = header() + timeSeriesBlock(shown, r, walk);
    appendCycle(data, meanCycle(cycles), "the mean of the evaluated cycles");
    for (size_t k = 0; k < cycles.size(); ++k) appendCycle(data, cycles[k], fmt::format("evaluated cycle {}", k + 1));
    writeFileAtomically((fs::path(plots_dir) / dat).string(), data);

    Script sc;
    sc.text = header();
    if (!cycles.empty()) {
      sc.figure(plots_dir, figureNamed(figures, "knee_angle"), knee_body(dat, cycles, s, r));
      sc.figure(plots_dir, figureNamed(figures, "knee_error"), error_body(dat, cycles, s, r));
    }
    sc.figure(plots_dir, figureNamed(figures, "coil_current"), current_body(dat, shown, r));
    sc.figure(plots_dir, figureNamed(figures, "damper"), damper_body(dat, shown, r));
    if (walk) sc.figure(plots_dir, figureNamed(figures, "ground_reaction"), ground_body(dat, shown, r));
    // A run that failed before its evaluated cycles has no knee angle or error figure.
    return runGnuplotCatching(plots_dir, sc, "run_plots");
  } catch (const std::exception& e) {
    return std::string("plots: ") + e.what();
  }
}

}  // namespace mrknee::io
