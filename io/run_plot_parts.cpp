// What the run's figures and compare's share (io/run_plot_parts.h).
#include "io/run_plot_parts.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "io/plot.h"

namespace mrknee::io::plot_parts {

namespace fs = std::filesystem;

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
  const biomech::EvaluationWindow window = biomech::evaluationWindow(s);
  for (int k = window.first_cycle; k < window.endCycle(); ++k) {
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
void appendCycle(std::string& data, const Cycle& c, const std::string& comment, bool with_grf) {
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

std::string gaitLabel(const biomech::Scenario& s) { return s.gait.file.empty() ? s.gait.source : s.gait.file; }

void Script::figure(const std::string& dir, const PlotFigure& f, const std::string& body) {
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

}  // namespace mrknee::io::plot_parts
