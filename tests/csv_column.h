// Reading one column of a shared-data CSV in a test, independent of the library's readers:
// a header of names, then rows; the column found by name. A cell 'nan' reads as NaN.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrknee::testing {

inline std::vector<double> csvColumn(const std::filesystem::path& path, const std::string& name) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  auto split = [](std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error(path.string() + ": no column " + name);
  std::vector<double> v;
  while (std::getline(in, line))
    if (!split(line).empty()) v.push_back(std::stod(split(line).at(static_cast<std::size_t>(it - header.begin()))));
  return v;
}

}  // namespace mrknee::testing
