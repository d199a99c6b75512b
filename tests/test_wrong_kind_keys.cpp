// A list or a section where a key belongs (`[1, 2]: 3`), in a scenario, a sweep
// or a variants file, is bad input: exit 2 naming the file and line, not yaml-cpp's
// "bad conversion" escaping as exit 1 (found by the fuzz targets of issue 25, item 19).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;

namespace {

TEST(WrongKindKeys, AreBadInputNamingTheFileAndLine) {
  const fs::path d = fs::temp_directory_path() / ("mrknee-wrongkind-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  struct Case {
    const char* file;
    const char* text;
    const char* command;
    const char* place;
  };
  const Case cases[] = {
      {"scenario.yaml", "sim: {cycles: 1}\n[1, 2]: 3\n", "simulate", "scenario.yaml:2: "},
      {"sweep.yaml", "random:\n  count: 2\n  keys: {[a]: {choice: [pd]}}\n", "sweep", "sweep.yaml:3: "},
      {"set.yaml", "set: {sim: {[x]: 1}}\nlist: [{controller.type: pd}]\n", "sweep", "set.yaml:1: "},
      {"variants.yaml", "variants:\n  - {name: a, {b: 1}: 2}\n", "geometry", "variants.yaml:2: "},
  };
  for (const auto& c : cases) {
    std::ofstream(d / c.file) << c.text;
    const auto r = runProgram(std::string(c.command) + " " + (d / c.file).string() + " --out " + (d / "out").string());
    EXPECT_EQ(r.status, 2) << c.file << ": " << r.output;
    EXPECT_NE(r.output.find(c.place), std::string::npos) << c.file << ": " << r.output;
    EXPECT_NE(r.output.find("a list or a section where a word belongs"), std::string::npos) << c.file << ": " << r.output;
    EXPECT_FALSE(fs::exists(d / "out")) << c.file;
  }
  fs::remove_all(d);
}

}  // namespace
