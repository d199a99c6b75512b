#include "studies/sweeps/results.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/metric_fields.h"
#include "io/outputs.h"

namespace mrknee::sweeps {

using io::metricsJson;

namespace fs = std::filesystem;
using biomech::KeyValue;

const std::vector<std::string>& sweepMetricColumns() {
  // metrics.json's figures, in its order, from their one table (io/metric_fields.h:
  // the scalar metrics, a swing replay's foot, whole-cycle walking). A test
  // (tests/test_metric_table.cpp) checks that metrics.json has no figure missing here.
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = io::metricColumns();
    c.insert(c.end(), {
      // `bound: true` sweeps (bound/bound.h): the condition's own cost under the
      // bound's cost, the bound's cost and errors (its Simbody replay), and the
      // efficiency (the bound's cost over the condition's). Empty otherwise.
      "cost_deg2_s", "bound_cost_deg2_s", "bound_rms_error_deg", "bound_swing_rms_error_deg",
      "bound_max_pos_error_deg", "bound_max_neg_error_deg", "efficiency",
      // The count of metrics.json's list (walking's trips are above): what makes a
      // condition's status stroke-limit or trips (issue 13), beside the status.
      "stroke_limit_events"});
    return c;
  }();
  return columns;
}

std::vector<std::optional<double>> sweepMetricValues(const biomech::Scenario& s, const biomech::RunResult& r) {
  const auto j = nlohmann::json::parse(metricsJson(s, r));
  std::vector<std::optional<double>> out;
  for (const auto& name : sweepMetricColumns()) {
    const auto it = j.find(name);
    if (it != j.end() && it->is_array()) out.push_back(static_cast<double>(it->size()));
    else out.push_back(it != j.end() && it->is_number() ? std::optional<double>(it->get<double>()) : std::nullopt);
  }
  return out;
}

namespace {
nlohmann::ordered_json valueJson(const KeyValue& v) {
  return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}
KeyValue valueFromJson(const nlohmann::ordered_json& j) {
  if (j.is_boolean()) return j.get<bool>();
  if (j.is_number_integer()) return j.get<long long>();
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) return j.get<std::string>();
  return j.get<std::vector<double>>();
}
std::string csvField(const std::string& s, bool always_quote) {
  if (!always_quote && s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

nlohmann::ordered_json conditionJson(const ConditionRecord& c, const std::string& sweep_hash) {
  nlohmann::ordered_json j;
  j["id"] = c.id;
  j["sweep_hash"] = sweep_hash;
  j["status"] = c.status;
  j["error"] = c.error;
  auto values = nlohmann::ordered_json::object();
  for (size_t k = 0; k < c.keys.size(); ++k) values[c.keys[k]] = valueJson(c.values[k]);
  j["values"] = values;
  // JSON numbers are written with the shortest text that reads back to the same
  // double (nlohmann), so the metrics keep full precision.
  auto metrics = nlohmann::ordered_json::object();
  for (size_t m = 0; m < c.metrics.size(); ++m)
    metrics[sweepMetricColumns()[m]] = c.metrics[m] ? nlohmann::ordered_json(*c.metrics[m]) : nlohmann::ordered_json();
  j["metrics"] = metrics;
  return j;
}

ConditionRecord conditionFromJson(const nlohmann::ordered_json& j, const std::string& sweep_hash) {
  if (j.at("sweep_hash").get<std::string>() != sweep_hash) throw std::runtime_error("from a different sweep");
  ConditionRecord c;
  c.id = j.at("id").get<size_t>();
  c.status = j.at("status").get<std::string>();
  c.error = j.at("error").get<std::string>();
  for (const auto& [k, v] : j.at("values").items()) {
    c.keys.push_back(k);
    c.values.push_back(valueFromJson(v));
  }
  const auto& m = j.at("metrics");
  if (!m.empty())
    for (const auto& name : sweepMetricColumns()) {
      const auto it = m.find(name);
      c.metrics.push_back(it != m.end() && it->is_number() ? std::optional<double>(it->get<double>()) : std::nullopt);
    }
  return c;
}

std::string conditionPath(const std::string& dir, size_t id) {
  return (fs::path(dir) / "conditions" / (std::to_string(id) + ".json")).string();
}

std::map<size_t, ConditionRecord> readConditions(const std::string& dir, const std::string& sweep_hash) {
  std::map<size_t, ConditionRecord> out;
  const fs::path d = fs::path(dir) / "conditions";
  if (!fs::is_directory(d)) return out;
  for (const auto& e : fs::directory_iterator(d)) {
    if (e.path().extension() != ".json") continue;  // skips *.json.tmp.<pid> of a killed writer
    std::ifstream in(e.path(), std::ios::binary);
    try {
      auto c = conditionFromJson(nlohmann::ordered_json::parse(in), sweep_hash);
      if (e.path().stem() == std::to_string(c.id)) out.emplace(c.id, std::move(c));
    } catch (const std::exception&) {
    }
  }
  return out;
}

std::string resultsCsv(const std::vector<std::string>& keys, const std::map<size_t, ConditionRecord>& rows) {
  std::string s = "condition";
  for (const auto& k : keys) s += "," + csvField(k, false);
  for (const auto& m : sweepMetricColumns()) s += "," + m;
  s += ",status,error\n";
  for (const auto& [id, c] : rows) {
    s += std::to_string(id);
    for (const auto& v : c.values) s += "," + csvField(biomech::formatValue(v), false);
    for (size_t m = 0; m < sweepMetricColumns().size(); ++m)
      s += m < c.metrics.size() && c.metrics[m] ? fmt::format(",{}", *c.metrics[m]) : std::string(",");
    s += "," + c.status + "," + csvField(c.error, true) + "\n";
  }
  return s;
}

}  // namespace mrknee::sweeps
