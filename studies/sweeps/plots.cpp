#include <cmath>
#include "studies/sweeps/plots.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "biomech/scenario_keys.h"
#include "io/plot.h"

namespace mrknee::sweeps {

// The figures are drawn by the command line's gnuplot writer (io/plot.h).
using namespace io;

namespace {
struct Headline {
  const char* metric;
  const char* words;
};
const Headline kHeadline[] = {
    {"max_pos_error_deg", "largest positive knee error (deg)"},
    {"max_neg_error_deg", "largest negative knee error (deg)"},
    {"rms_error_deg", "RMS knee error over the cycle (deg)"},
    {"swing_rms_error_deg", "RMS knee error in swing (deg)"},
    {"saturated_fraction", "fraction of samples at the current limit"},
    {"electrical_energy_per_cycle_J", "coil electrical energy per cycle (J)"},
};

bool numeric(const biomech::KeyValue& v) { return std::holds_alternative<double>(v) || std::holds_alternative<long long>(v); }
double asDouble(const biomech::KeyValue& v) {
  return std::holds_alternative<double>(v) ? std::get<double>(v) : static_cast<double>(std::get<long long>(v));
}
}  // namespace

std::string keyInWords(const std::string& key) {
  const biomech::KeyDef* def = biomech::findKey(key);
  if (!def || def->doc.empty()) return key;
  std::string words = def->doc.substr(0, def->doc.find(';'));
  while (!words.empty() && words.back() == ' ') words.pop_back();
  return words.empty() ? key : words;
}

std::string metricInWords(const std::string& metric) {
  for (const auto& h : kHeadline)
    if (metric == h.metric) return h.words;
  return metric;
}

std::string writeSweepPlots(const std::string& plots_dir, const std::vector<std::string>& keys,
                            const std::map<size_t, ConditionRecord>& rows, const std::string& mode) {
  std::vector<const ConditionRecord*> ok;
  for (const auto& [id, c] : rows)
    // Every complete run (a fall keeps some walking figures but none of the headline ones).
    if (!c.metrics.empty() && c.status != "fell" && c.values.size() == keys.size()) ok.push_back(&c);
  if (ok.size() < 2) return "";
  if (!gnuplotAvailable())
    return gnuplotMissingMessage();
  const auto& columns = sweepMetricColumns();
  // Lines join the points of a grid only: a list's variants and a Monte Carlo's
  // draws have no order between them.
  const bool scatter = mode != "grid";
  std::vector<size_t> distinct_count(keys.size());
  for (size_t k = 0; k < keys.size(); ++k) {
    std::set<std::string> distinct;
    for (const auto* c : ok) distinct.insert(biomech::formatValue(c->values[k]));
    distinct_count[k] = distinct.size();
  }
  // A list whose rows are named (a text key with a value per row, such as the
  // geometry variants' name): a point per row, in the legend by its name.
  std::optional<size_t> names;
  if (mode == "list" && ok.size() <= 21)
    for (size_t k = 0; k < keys.size() && !names; ++k)
      if (std::holds_alternative<std::string>(ok.front()->values[k]) && distinct_count[k] == ok.size()) names = k;
  std::filesystem::create_directories(plots_dir);
  // The figures are drawn after the conditions, one gnuplot process each: drawn
  // one after another they were the sweep's serial tail (issue 14), so two draw at once.
  std::vector<std::pair<PlotSpec, std::string>> figures;
  try {
    for (size_t k = 0; k < keys.size(); ++k) {
      // Nothing to see against a key that does not vary.
      if (!numeric(ok.front()->values[k]) || distinct_count[k] < 2) continue;
      // Lines per value of the other key only when there are two keys and it has
      // few values (a grid); a Monte Carlo's continuous draws would give a line per point.
      std::optional<size_t> other;
      if (names) other = *names;
      else if (keys.size() == 2 && distinct_count[1 - k] >= 2 && distinct_count[1 - k] <= 8) other = 1 - k;
      for (const auto& h : kHeadline) {
        const size_t m = std::find(columns.begin(), columns.end(), h.metric) - columns.begin();
        // Lines keyed by the other key's value, numbers in numeric order (500 before 1000).
        std::map<std::pair<double, std::string>, std::vector<std::pair<double, double>>> lines;
        // A condition without the metric (a run that failed: a fall, a divergence)
        // is a gap in its line, NaN to gnuplot, so no line joins across it.
        size_t gaps = 0;
        for (const auto& [id, row] : rows) {
          const ConditionRecord* c = &row;
          if (c->values.size() != keys.size()) continue;
          const bool has = m < c->metrics.size() && c->metrics[m];
          if (!has && (scatter || !numeric(c->values[k]))) continue;
          gaps += has ? 0 : 1;
          {
            const auto& v = other ? c->values[*other] : c->values[k];
            const auto label = names   ? std::make_pair(static_cast<double>(c->id), biomech::formatValue(v))
                               : other ? std::make_pair(numeric(v) ? asDouble(v) : 0.0,
                                                        keyInWords(keys[*other]) + " = " + biomech::formatValue(v))
                                     : std::make_pair(0.0, std::string(scatter ? (mode == "random" ? "each draw" : "each variant")
                                                                                : "each condition"));
            lines[label].emplace_back(asDouble(c->values[k]), has ? *c->metrics[m] : NAN);
          }
        }
        PlotSpec spec;
        spec.title = fmt::format("{} against {}\n{} sweep, {} conditions ok{}", metricInWords(h.metric), keyInWords(keys[k]),
                                 mode == "random" ? "Monte Carlo" : mode, ok.size(),
                                 gaps ? fmt::format(", {} without it (failed: gaps in the lines)", gaps) : "");
        spec.xlabel = keyInWords(keys[k]);
        spec.ylabel = metricInWords(h.metric);
        spec.style = scatter ? PlotStyle::Points : PlotStyle::LinesPoints;
        spec.caption = fmt::format("swept key {}; metric {} of results.csv", keys[k], h.metric);
        for (auto& [order, pts] : lines) {
          std::sort(pts.begin(), pts.end());
          PlotSeries s{order.second, {}, {}};
          for (const auto& [x, y] : pts) s.x.push_back(x), s.y.push_back(y);
          spec.series.push_back(std::move(s));
        }
        if (!spec.series.empty()) figures.emplace_back(std::move(spec), plots_dir + "/" + h.metric + "_vs_" + keys[k]);
      }
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  std::atomic<size_t> next{0};
  std::mutex m;
  std::string error;
  auto draw = [&] {
    for (size_t i; (i = next++) < figures.size();) try {
        plotLines(figures[i].first, figures[i].second);
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> lock(m);
        if (error.empty()) error = e.what();
      }
  };
  std::thread other(draw);
  draw();
  other.join();
  return error;
}

}  // namespace mrknee::sweeps
