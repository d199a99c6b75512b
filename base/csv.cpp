#include "base/csv.h"

#include <sstream>

namespace mrknee {

std::string trimCell(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCells(const std::string& line, char sep, CellSpace space) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, sep);) out.push_back(space == CellSpace::Trim ? trimCell(c) : c);
  if (!line.empty() && line.back() == sep) out.emplace_back();  // the trailing empty cell
  return out;
}

}  // namespace mrknee
