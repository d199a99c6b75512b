// Issue 13: the defects a new user reproduced, one test each, through the program
// as the user ran it (exit status, message, and that nothing was half-written).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;

namespace {
// A fresh directory of its own per test, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("mrknee_defects_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string operator/(const std::string& f) const { return (path / f).string(); }
};

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

// 1. A run name is a directory under runs/: no separators, no "..".
TEST(UserDefects, RunNameCannotEscapeTheRunsFolder) {
  TempDir d("name");
  for (const char* name : {"../../escape", "/tmp/x/abs", "a/b", ".."}) {
    const auto r = runProgram("simulate --quiet --set name=" + std::string(name) + " --out " + (d / "out"));
    EXPECT_EQ(r.status, 2) << name << ": " << r.output;
    EXPECT_TRUE(has(r.output, "key name")) << r.output;
  }
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// 3. YAML requires unique keys: a repeated section is an error naming both lines.
TEST(UserDefects, DuplicateKeyIsAnErrorWithBothLines) {
  TempDir d("dup");
  write(d / "dup.yaml", "sim:\n  cycles: 3\nsim:\n  cycles: 2\n");
  const auto r = runProgram("simulate " + (d / "dup.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "dup.yaml:3: key sim")) << r.output;
  EXPECT_TRUE(has(r.output, "line 1")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// 4. A directory given as a gait file: exit 2 naming the key, not an I/O error.
TEST(UserDefects, GaitFileThatIsADirectoryIsBadInput) {
  TempDir d("gaitdir");
  const auto r = runProgram("simulate --quiet --set gait.file=" + d.path.string() + " --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "key gait.file")) << r.output;
  EXPECT_TRUE(has(r.output, "directory")) << r.output;
  EXPECT_FALSE(has(r.output, "underflow")) << r.output;
}

// 11. simulate's motion.mot holds sim.cycles strides: it is not one stride.
TEST(UserDefects, MultiStrideMotionFileIsRefusedWithHowToGiveOne) {
  TempDir d("multistride");
  ASSERT_EQ(runProgram("simulate --quiet --out " + (d / "run")).status, 0);
  const auto r = runProgram("simulate --quiet --set gait.file=" + (d / "run/motion.mot") + " --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "key gait.file")) << r.output;
  EXPECT_TRUE(has(r.output, "3 strides")) << r.output;
  EXPECT_TRUE(has(r.output, "one stride")) << r.output;
  EXPECT_FALSE(fs::exists(d.path / "out"));
}

// 14. A known section given a scalar is not an unknown key.
TEST(UserDefects, SectionGivenAScalarSaysSo) {
  TempDir d("section");
  write(d / "s.yaml", "sim: 5\n");
  const auto r = runProgram("simulate " + (d / "s.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(has(r.output, "s.yaml:1: key sim: is a section")) << r.output;
  EXPECT_FALSE(has(r.output, "unknown key")) << r.output;
}

// 15. An empty scenario file runs the defaults, but says so.
TEST(UserDefects, EmptyScenarioFileWarns) {
  TempDir d("empty");
  write(d / "e.yaml", "");
  const auto r = runProgram("simulate " + (d / "e.yaml") + " --quiet --out " + (d / "out"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(has(r.output, "warning")) << r.output;
  EXPECT_TRUE(has(r.output, "empty")) << r.output;
}
