#include "io/damper_data.h"
#include "io/input_file.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "base/csv.h"
#include "base/errors.h"

namespace mrknee::io {

namespace {

// Fewer rows than this cannot fix even the three-parameter Bingham law per level
// with any redundancy.
constexpr size_t kMinRows = 10;

}  // namespace

std::vector<double> velocityByDifferences(const std::vector<double>& t, const std::vector<double>& x) {
  const size_t n = t.size();
  std::vector<double> v(n, 0.0);
  if (n < 3) return v;
  auto three = [&](size_t a, size_t b, size_t c, size_t at) {  // derivative of the parabola through a, b, c at `at`
    const double ta = t[a], tb = t[b], tc = t[c], s = t[at];
    return x[a] * (2 * s - tb - tc) / ((ta - tb) * (ta - tc)) + x[b] * (2 * s - ta - tc) / ((tb - ta) * (tb - tc)) +
           x[c] * (2 * s - ta - tb) / ((tc - ta) * (tc - tb));
  };
  v[0] = three(0, 1, 2, 0);
  for (size_t i = 1; i + 1 < n; ++i) v[i] = three(i - 1, i, i + 1, i);
  v[n - 1] = three(n - 3, n - 2, n - 1, n - 1);
  return v;
}

DamperRecord parseDamperRecord(const std::string& text, const std::string& origin) {
  std::stringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    header = splitCells(line, ',', CellSpace::Trim);
    break;
  }
  if (header.empty()) throw InputError(origin + ": no header row (time_s, displacement_mm, velocity_mm_s, current_A, force_N)");
  const int header_line = line_no;
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) col[header[i]] = i;
  auto need = [&](const std::string& name) {
    if (!col.count(name)) {
      std::string found;
      for (const auto& h : header) found += (found.empty() ? "" : ", ") + h;
      // One header cell holding the names split by another character: a CSV
      // written with a ';' or tab delimiter (a spreadsheet's locale setting).
      std::string hint;
      if (header.size() == 1)
        for (const char* sep : {";", "\t", "|"})
          if (header[0].find(sep[0]) != std::string::npos)
            hint = fmt::format("; the header has no ',' but '{}': the file must be comma-separated",
                               sep[0] == '\t' ? "tab" : sep);
      throw InputError(fmt::format("{}:{}: column {}: missing (found: {}){}", origin, header_line, name, found, hint));
    }
  };
  need("current_A");
  need("force_N");
  need("displacement_mm");
  DamperRecord r;
  r.has_time = col.count("time_s") > 0;
  r.velocity_measured = col.count("velocity_mm_s") > 0;
  if (!r.has_time && !r.velocity_measured)
    throw InputError(fmt::format("{}:{}: column time_s: missing, and no velocity_mm_s either (one of them is needed)",
                                 origin, header_line));
  std::vector<std::pair<std::string, std::vector<double>*>> wanted{{"displacement_mm", &r.motion.x_mm},
                                                                   {"current_A", &r.motion.current_a},
                                                                   {"force_N", &r.force_n}};
  if (r.has_time) wanted.push_back({"time_s", &r.motion.t_s});
  if (r.velocity_measured) wanted.push_back({"velocity_mm_s", &r.motion.v_mm_s});
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> cells = splitCells(line, ',', CellSpace::Trim);
    for (auto& [name, into] : wanted) {
      const size_t c = col.at(name);
      if (c >= cells.size())
        throw InputError(fmt::format("{}:{}: column {}: missing value ({} cells, {} expected)", origin, line_no, name,
                                     cells.size(), header.size()));
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0' || !std::isfinite(v))
        throw InputError(fmt::format("{}:{}: column {}: not a finite number: '{}'", origin, line_no, name, cells[c]));
      into->push_back(v);
    }
    if (r.has_time && r.motion.t_s.size() > 1 && !(r.motion.t_s.back() > r.motion.t_s[r.motion.t_s.size() - 2]))
      throw InputError(fmt::format("{}:{}: column time_s: time does not increase ({} after {})", origin, line_no,
                                   r.motion.t_s.back(), r.motion.t_s[r.motion.t_s.size() - 2]));
    r.line.push_back(line_no);
  }
  if (r.force_n.size() < kMinRows)
    throw InputError(fmt::format("{}:{}: too few rows: {} (at least {})", origin, line_no, r.force_n.size(), kMinRows));
  if (!r.has_time)
    for (size_t k = 0; k < r.force_n.size(); ++k) r.motion.t_s.push_back(static_cast<double>(k));  // order only
  if (!r.velocity_measured) r.motion.v_mm_s = velocityByDifferences(r.motion.t_s, r.motion.x_mm);
  return r;
}

DamperRecord readDamperRecord(const std::string& path) {
  const std::string text = readInputFile(path, "damper data file");
  return parseDamperRecord(text, path);
}

std::string damperRecordCsv(const actuators::DamperMotion& m, const std::vector<double>& force_n) {
  std::string csv = "time_s,displacement_mm,velocity_mm_s,current_A,force_N\n";
  for (size_t k = 0; k < m.size(); ++k)
    csv += fmt::format("{:.6f},{:.9g},{:.9g},{:.6g},{:.9g}\n", m.t_s[k], m.x_mm[k], m.v_mm_s[k], m.current_a[k], force_n[k]);
  return csv;
}

}  // namespace mrknee::io
