// The summary `mrknee simulate` prints: every value of a walk's table in one
// column (issue 25, item 20: the compensation line stood out of it).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include <unistd.h>

#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;

namespace {

TEST(SummaryTable, EveryValueOfAWalkEndsInOneColumn) {
  const fs::path out = fs::temp_directory_path() / ("mrknee-summary-walk-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = runProgram("simulate --set mode=walk --set sim.cycles=3 --set sim.eval_cycles=1 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  // The header row's "mrknee" ends the values' column; every row after it has
  // its value end there, followed by the three spaces before the reference column.
  const std::string header = "  metric";
  std::istringstream lines(r.output);
  std::string line;
  size_t end = std::string::npos;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.rfind(header, 0) == 0) {
      end = line.find("mrknee") + 6;
      continue;
    }
    if (end == std::string::npos || line.rfind("  ", 0) != 0 || line[2] == ' ') continue;
    // A row: label, value, reference; the lines between sections have no reference column.
    if (line.rfind("  walking,", 0) == 0 || line.rfind("  knee causes", 0) == 0 || line.rfind("  real-time", 0) == 0 ||
        line.rfind("  files in", 0) == 0)
      continue;
    ++rows;
    ASSERT_GT(line.size(), end + 3) << line;
    EXPECT_NE(line[end - 1], ' ') << "value not at column " << end << ":\n" << line;
    EXPECT_EQ(line.substr(end, 3), "   ") << "value not at column " << end << ":\n" << line;
  }
  EXPECT_GT(rows, 25) << r.output;
  EXPECT_NE(r.output.find("compensation (sound leg + regulator, J)"), std::string::npos) << r.output;
  fs::remove_all(out);
}

}  // namespace
