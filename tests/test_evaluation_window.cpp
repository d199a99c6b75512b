// biomech::evaluationWindow, the one window the metrics, the walk's strides, the
// bound and the plots use (issue 24): it must say what a run reports, to the bit.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "biomech/scenario.h"
#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;

namespace {

struct Case {
  const char* mode;
  int cycles, eval_cycles;
};

class EvaluationWindow : public ::testing::TestWithParam<Case> {};

TEST_P(EvaluationWindow, IsWhatTheRunReports) {
  const Case c = GetParam();
  const fs::path out = fs::temp_directory_path() / ("mrknee-eval-window-" + std::string(c.mode) + std::to_string(c.cycles) +
                                                    "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string sets = std::string("--set mode=") + c.mode + " --set sim.cycles=" + std::to_string(c.cycles) +
                           " --set sim.eval_cycles=" + std::to_string(c.eval_cycles);
  const auto r = runProgram("simulate --quiet " + sets + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(out / "metrics.json"));

  mrknee::biomech::Scenario s;
  s.mode = std::string(c.mode) == "walk" ? mrknee::biomech::Mode::Walk : mrknee::biomech::Mode::Bench;
  s.sim.cycles = c.cycles, s.sim.eval_cycles = c.eval_cycles;
  const auto model = mrknee::biomech::describe(s);
  const mrknee::biomech::EvaluationWindow& w = model->eval;
  EXPECT_EQ(w.first_cycle, c.cycles - c.eval_cycles);
  EXPECT_EQ(w.cycles, c.eval_cycles);
  EXPECT_EQ(w.endCycle(), c.cycles);
  // The definition, independently of the function: the last eval_cycles cycles of the resolved cycle time.
  const double T = model->scenario.gait.cycle_s;
  ASSERT_GT(T, 0.0);
  EXPECT_DOUBLE_EQ(w.end_s, c.cycles * T);
  EXPECT_DOUBLE_EQ(w.end_s - w.start_s, c.eval_cycles * T);
  // Exact: the window and metrics.json's figures are the same products.
  EXPECT_EQ(w.start_s, j.at("eval_start_s").get<double>());
  EXPECT_EQ(w.end_s, j.at("eval_end_s").get<double>());
  EXPECT_EQ(w.start_s, mrknee::biomech::evaluationWindow(model->scenario).start_s);
  if (s.mode == mrknee::biomech::Mode::Bench) {
    // The per-cycle entries are the window's cycles (1-based in the file).
    const auto& cycles = j.at("cycles");
    ASSERT_EQ(cycles.size(), static_cast<size_t>(w.cycles));
    EXPECT_EQ(cycles.front().at("cycle").get<int>(), w.first_cycle + 1);
    EXPECT_EQ(cycles.back().at("end_s").get<double>(), w.end_s);
  } else {
    // The evaluated strides are the window's (0-based index).
    const auto& strides = j.at("strides");
    ASSERT_FALSE(strides.empty());
    EXPECT_EQ(strides.front().at("stride").get<int>(), w.first_cycle);
    EXPECT_LE(strides.size(), static_cast<size_t>(w.cycles));
  }
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(TwoSettings, EvaluationWindow,
                         ::testing::Values(Case{"bench", 3, 2}, Case{"bench", 5, 1}, Case{"walk", 3, 2},
                                           Case{"walk", 4, 1}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.mode) + std::to_string(i.param.cycles) + "_" +
                                  std::to_string(i.param.eval_cycles);
                         });

}  // namespace
