#include "io/run_plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/outputs.h"
#include "io/plot.h"

namespace mrknee::io {

namespace fs = std::filesystem;

namespace {

// Palette indices (plotPalette) and gnuplot line types (index + 1).
constexpr int kBlue = 1, kVermillion = 2, kGreen = 3, kPurple = 4, kSky = 6, kBlack = 7;
constexpr double kSeedPct[] = {14, 62, 77}, kSeedErr[] = {-4.7, 9.4, -3.8};  // Zuo et al. 2021, Fig. 21

struct CyclePoint {
  double pct, knee, ref, err;  // pct NaN: a gap (no samples there)
  double grf_bw = 0;           // walking: the vertical ground reaction, body weights (0 elsewhere)
};
using Cycle = std::vector<CyclePoint>;

std::string q(const std::string& s) { return gnuplotQuote(s); }

double cycleSeconds(const biomech::Scenario& s) { return s.gait.cycle_s > 0 ? s.gait.cycle_s : 1.0; }
// Two samples further apart than this are not joined by a line (swing replays).
double gapSeconds(const biomech::Scenario& s) { return 2.5 / s.controller.rate_hz; }

// The evaluated cycles (biomech/metrics.cpp: the last sim.eval_cycles of
// sim.cycles), each from its 0 % to its 100 %, the gait percent from the time,
// or from the person's own gait clock when it keeps one (walk.person state:
// folded by t, its strides of another length smeared across the figure).
std::vector<Cycle> evaluatedCycles(const biomech::Scenario& s, const biomech::RunResult& r) {
  const double T = cycleSeconds(s), gap = gapSeconds(s), eps = 1e-9;
  const bool own_clock = r.walk_rows.size() == r.rows.size() && !r.walk_rows.empty() && !std::isnan(r.walk_rows[0].tau_s);
  const double bw = r.gait && r.gait->body_weight_n > 0 ? r.gait->body_weight_n : 1.0;
  std::vector<Cycle> out;
  for (int k = s.sim.cycles - s.sim.eval_cycles; k < s.sim.cycles; ++k) {
    Cycle c;
    double last = NAN;
    for (size_t i = 0; i < r.rows.size(); ++i) {
      const auto& x = r.rows[i];
      const double clock = own_clock ? r.walk_rows[i].tau_s : x.time_s;
      if (clock < k * T - eps || clock > (k + 1) * T + eps) continue;
      if (!std::isnan(last) && x.time_s - last > gap) c.push_back({NAN, 0, 0, 0});
      const double grf = i < r.walk_rows.size() ? r.walk_rows[i].grf_y_n / bw : 0.0;
      c.push_back({(clock - k * T) / T * 100.0, x.knee_deg, x.knee_ref_deg, x.error_deg, grf});
      last = x.time_s;
    }
    if (c.size() >= 2) out.push_back(std::move(c));
  }
  return out;
}

// The mean of the cycles on a grid of 0.1 %, each interpolated linearly between
// its samples; a grid point no cycle covers is a gap.
Cycle meanCycle(const std::vector<Cycle>& cycles) {
  constexpr int n = 1000;
  std::vector<CyclePoint> sum(n + 1, {0, 0, 0, 0});
  std::vector<int> count(n + 1, 0);
  for (const auto& c : cycles) {
    for (size_t j = 0; j + 1 < c.size(); ++j) {
      const auto &a = c[j], &b = c[j + 1];
      if (std::isnan(a.pct) || std::isnan(b.pct) || b.pct <= a.pct) continue;
      const int from = static_cast<int>(std::ceil(a.pct * n / 100.0 - 1e-9));
      const int to = static_cast<int>(std::floor(b.pct * n / 100.0 + 1e-9));
      for (int g = std::max(from, 0); g <= std::min(to, n); ++g) {
        const double p = g * 100.0 / n;
        // A grid point on a sample is counted once, from the segment it starts.
        if (g == to && j + 2 < c.size() && !std::isnan(c[j + 2].pct) && std::abs(p - b.pct) < 1e-9) continue;
        const double w = (p - a.pct) / (b.pct - a.pct);
        sum[g].knee += a.knee + w * (b.knee - a.knee);
        sum[g].ref += a.ref + w * (b.ref - a.ref);
        sum[g].err += a.err + w * (b.err - a.err);
        sum[g].grf_bw += a.grf_bw + w * (b.grf_bw - a.grf_bw);
        ++count[g];
      }
    }
  }
  Cycle mean;
  for (int g = 0; g <= n; ++g) {
    if (!count[g]) {
      if (!mean.empty() && !std::isnan(mean.back().pct)) mean.push_back({NAN, 0, 0, 0});
      continue;
    }
    mean.push_back({g * 100.0 / n, sum[g].knee / count[g], sum[g].ref / count[g], sum[g].err / count[g],
                    sum[g].grf_bw / count[g]});
  }
  return mean;
}

// with_grf (a comparison of walks): a fifth column, the vertical ground reaction in body weights.
void appendCycle(std::string& data, const Cycle& c, const std::string& comment, bool with_grf = false) {
  data += "# " + comment + "\n# gait_percent knee_deg knee_ref_deg error_deg" + (with_grf ? " grf_y_bw\n" : "\n");
  auto back = std::back_inserter(data);
  for (const auto& p : c) {
    if (std::isnan(p.pct))
      data += "\n";
    else if (with_grf)
      fmt::format_to(back, "{:.4f} {:.6f} {:.6f} {:.6f} {:.6f}\n", p.pct, p.knee, p.ref, p.err, p.grf_bw);
    else
      fmt::format_to(back, "{:.4f} {:.6f} {:.6f} {:.6f}\n", p.pct, p.knee, p.ref, p.err);
  }
  data += "\n\n";
}

// A figure drawn twice, as PNG and as SVG, from one body of gnuplot commands.
struct Script {
  std::string text;
  std::vector<std::string> outputs;
  void figure(const std::string& dir, const PlotFigure& f, const std::string& body) {
    text += "\n# " + f.name + ": " + f.what + "\nreset\n" + gnuplotPreamble();
    for (const char* ext : {"png", "svg"}) {
      const std::string file = f.name + "." + ext;
      text += std::string(ext) == "png"
                  ? fmt::format("set terminal pngcairo noenhanced size {},{} font \",11\"\n", f.width, f.height)
                  : fmt::format("set terminal svg noenhanced size {},{} dynamic font \",11\"\n", f.width, f.height);
      text += "set output " + q(gnuplotTemp(file)) + "\n" + body + "unset output\n";
      outputs.push_back((fs::path(dir) / file).string());
    }
  }
};

const PlotFigure& figureNamed(const std::vector<PlotFigure>& fs, const std::string& name) {
  for (const auto& f : fs)
    if (f.name == name) return f;
  throw std::logic_error("no figure " + name);
}

// The seed's checkpoints, as a datablock and as the plot clauses marking them.
// They were measured on a person walking on the worn prosthesis (README, "What
// limits them"), not on the seed's bench: the label says so.
std::string seedBlock() {
  std::string s = "$seed << EOD\n";
  for (int i = 0; i < 3; ++i) s += fmt::format("{} {}\n", kSeedPct[i], kSeedErr[i]);
  return s + "EOD\n";
}
std::string checkpointLines() {
  std::string s;
  for (double p : kSeedPct) s += fmt::format("set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 3 lc rgb \"#808080\" lw 1\n", p);
  return s;
}
std::string seedClauses(int lt) {
  return fmt::format(
      "$seed using 1:2 with points lt {} pt 9 ps 2.2 title \"Zuo et al. 2021, Fig. 21, a person walking on the worn "
      "prosthesis: +9.4 deg at 62 %, -4.7 deg at 14 %, -3.8 deg at 77 %\", \\\n  $seed using 1:2:(sprintf(\"%+.1f\", $2)) with labels offset 0,1.3 "
      "tc lt {} notitle",
      lt, lt);
}

// What commanded the run: the scenario's controller, or what RunResult::law_label names (the bound's schedule).
std::string runLabel(const biomech::Scenario& s, const biomech::RunResult& r) {
  const std::string law = r.law_label.empty() ? s.controller.type + " controller" : r.law_label;
  return fmt::format("{} ({} mode, {})", s.name, biomech::modeName(s.mode), law);
}
std::string gaitLabel(const biomech::Scenario& s) { return s.gait.file.empty() ? s.gait.source : s.gait.file; }

std::string cyclesLabel(size_t n, const biomech::RunResult& r, const biomech::Scenario& s) {
  const double T = cycleSeconds(s);
  const double a = (s.sim.cycles - s.sim.eval_cycles) * T, b = s.sim.cycles * T;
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
  const double a = (s.sim.cycles - s.sim.eval_cycles) * cycleSeconds(s);
  if (a <= shownFrom(s)) return "; every cycle shown is evaluated";
  return fmt::format("; shaded: the evaluated cycle{}; before, the run settles (not evaluated)",
                     s.sim.eval_cycles == 1 ? "" : "s");
}

// The time axis (what shownFrom says) and the evaluated cycles shaded.
std::string evalWindow(const biomech::Scenario& s) {
  const double T = cycleSeconds(s), from = shownFrom(s), end = s.sim.cycles * T;
  const double a = std::max(from, (s.sim.cycles - s.sim.eval_cycles) * T);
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

std::string runGnuplotCatching(const std::string& dir, Script& sc, const std::string& stem) {
  try {
    runGnuplot((fs::path(dir) / (stem + ".gp")).string(), sc.text, sc.outputs,
               (fs::path(dir) / (stem + ".gnuplot.log")).string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string header() {
  return "# written by mrknee; rerun with `gnuplot FILE.gp` in this directory (the pictures go to NAME.tmp,\n"
         "# renamed into place by mrknee when gnuplot succeeds)\n";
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

std::vector<PlotFigure> comparePlotFigures(bool walk) {
  std::vector<PlotFigure> f{
      {"knee_angle", 1000, 650, "knee angle of each controller (mean of the evaluated cycles) and the reference"},
      {"knee_error", 1000, 650, "knee error of each controller (mean of the evaluated cycles), the seed's checkpoints"}};
  if (walk)
    f.push_back({"ground_reaction", 1000, 650,
                 "vertical ground reaction on the prosthetic foot of each controller (mean of the evaluated strides)"});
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
