#include "cli/sweep_plots.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "cli/plot.h"

namespace mrknee::cli {

namespace {
const char* const kHeadline[] = {"max_pos_error_deg",   "max_neg_error_deg",  "rms_error_deg",
                                 "swing_rms_error_deg", "saturated_fraction", "electrical_energy_per_cycle_J"};

bool numeric(const biomech::KeyValue& v) { return std::holds_alternative<double>(v) || std::holds_alternative<long long>(v); }
double asDouble(const biomech::KeyValue& v) {
  return std::holds_alternative<double>(v) ? std::get<double>(v) : static_cast<double>(std::get<long long>(v));
}
// gnuplot's enhanced text reads _ as a subscript; plotLines quotes the backslash.
std::string literal(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}
}  // namespace

std::string writeSweepPlots(const std::string& plots_dir, const std::vector<std::string>& keys,
                            const std::map<size_t, ConditionRecord>& rows) {
  std::vector<const ConditionRecord*> ok;
  for (const auto& [id, c] : rows)
    if (!c.metrics.empty() && c.values.size() == keys.size()) ok.push_back(&c);  // every complete run
  if (ok.size() < 2) return "";
  if (!gnuplotAvailable()) return "gnuplot is not installed (Debian package gnuplot-nox); no plots were made";
  const auto& columns = sweepMetricColumns();
  std::filesystem::create_directories(plots_dir);
  try {
    for (size_t k = 0; k < keys.size(); ++k) {
      if (!numeric(ok.front()->values[k])) continue;
      // Lines per value of the other key only when there are two keys and it has
      // few values (a grid); a Monte Carlo's continuous draws would give a line per point.
      std::optional<size_t> other;
      if (keys.size() == 2) {
        std::set<std::string> distinct;
        for (const auto* c : ok) distinct.insert(biomech::formatValue(c->values[1 - k]));
        if (distinct.size() <= 8) other = 1 - k;
      }
      for (const char* metric : kHeadline) {
        const size_t m = std::find(columns.begin(), columns.end(), metric) - columns.begin();
        // Lines keyed by the other key's value, numbers in numeric order (500 before 1000).
        std::map<std::pair<double, std::string>, std::vector<std::pair<double, double>>> lines;
        for (const auto* c : ok)
          if (m < c->metrics.size() && c->metrics[m]) {
            const auto& v = other ? c->values[*other] : c->values[k];
            const auto label = other ? std::make_pair(numeric(v) ? asDouble(v) : 0.0,
                                                      literal(keys[*other] + "=" + biomech::formatValue(v)))
                                     : std::make_pair(0.0, literal(metric));
            lines[label].emplace_back(asDouble(c->values[k]), *c->metrics[m]);
          }
        PlotSpec spec{literal(std::string(metric) + " vs " + keys[k]), literal(keys[k]), literal(metric), {}};
        for (auto& [order, pts] : lines) {
          const std::string& label = order.second;
          std::sort(pts.begin(), pts.end());
          PlotSeries s{label, {}, {}};
          for (const auto& [x, y] : pts) s.x.push_back(x), s.y.push_back(y);
          spec.series.push_back(std::move(s));
        }
        if (!spec.series.empty()) plotLines(spec, plots_dir + "/" + metric + "_vs_" + keys[k]);
      }
    }
  } catch (const PlotError& e) {
    return e.what();
  }
  return "";
}

}  // namespace mrknee::cli
