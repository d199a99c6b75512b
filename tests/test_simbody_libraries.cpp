// The two Simbody libraries give the same metrics: the Release build of Debian's
// source that ./mrknee.sh makes (NDEBUG, its casts static) and Debian's packaged
// libsimbody-dev (without NDEBUG). They run the same source, so they should
// agree to rounding; with the default 12-bit knee sensor a last-bit difference
// can move a run onto another branch of the quantised loop
// (tests/test_fast_integrator.cpp), so the bound is the model's own noise floor:
// the other library's metrics within 3 standard deviations of an ensemble of
// this build's runs started on the reference knee and a microdegree to a
// millidegree off (biomech/noise_floor.h).
//
// The other library's program is CMake's MRKNEE_COMPARE_PROGRAM: a mrknee built
// against the other Simbody. CI's sanitized build (.ci/sanitize, on Debian's
// library) is given the quick start's build/mrknee (on the Release library).
// Without one, or when it uses the same library, the tests are skipped.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biomech/noise_floor.h"
#include "biomech/run.h"
#include "biomech/simbody_build.h"
#include "io/scenario_yaml.h"
#include "program_run.h"

namespace b = mrknee::biomech;
namespace fs = std::filesystem;

namespace {

std::string otherProgram() { return MRKNEE_OTHER_PROGRAM; }

std::string runOther(const std::string& args, int* status) {
  const std::string cmd = otherProgram() + " " + args + " 2>&1";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int st = pclose(p);
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

// Skips unless the other program exists and was built against another Simbody.
bool haveOtherLibrary() {
  if (otherProgram().empty() || !fs::exists(otherProgram())) return false;
  int status = 0;
  const std::string v = runOther("--version", &status);
  return status == 0 && v.find(b::simbodyBuild()) == std::string::npos;
}

nlohmann::json metricsOf(const fs::path& dir) {
  const nlohmann::json j = nlohmann::json::parse(mrknee::testing::slurp(dir / "metrics.json"));
  fs::remove_all(dir);
  return j;
}

void expectSameMetrics(const std::vector<std::string>& sets) {
  if (!haveOtherLibrary())
    GTEST_SKIP() << "no mrknee built against the other Simbody library (configure with "
                    "-DMRKNEE_COMPARE_PROGRAM=<a mrknee built against the other one>; .ci/sanitize asan does): "
                    "this build's library is "
                 << b::simbodyBuild();
  b::Scenario s;
  std::string args;
  for (const std::string& kv : sets) {
    mrknee::io::applySet(s, kv);
    args += " --set " + kv;
  }
  const fs::path dir = fs::temp_directory_path() /
                       ("mrknee-simbody-libraries-" + std::to_string(::getpid()) + "-" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  int status = 0;
  const std::string cmd = "simulate --quiet --force --out " + dir.string() + args;
  const std::string out = runOther(cmd, &status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json other = metricsOf(dir);
  const mrknee::testing::ProgramRun own_run = mrknee::testing::runProgram(cmd);
  ASSERT_EQ(own_run.status, 0) << own_run.output;
  const nlohmann::json own = metricsOf(dir);
  std::cout << "this build: " << b::simbodyBuild() << "; the other: " << runOther("--version", &status)
            << "metrics.json " << (own == other ? "identical" : "different") << "\n";

  const b::MetricNoiseFloor floor = b::metricNoiseFloorOfStarts(s);
  for (size_t i = 0; i < floor.names.size(); ++i) {
    const std::string name = floor.names[i];
    ASSERT_TRUE(other.contains(name) && own.contains(name)) << name;
    const double x = other[name].get<double>();
    EXPECT_LE(std::abs(x - floor.mean[i]) / floor.sd[i], 3.0)
        << name << ": other library " << x << ", this build " << own[name].get<double>() << ", its ensemble "
        << floor.mean[i] << " +- " << floor.sd[i];
  }
}

}  // namespace

TEST(SimbodyLibraries, DefaultBenchMetricsAgree) { expectSameMetrics({}); }

// A walk of 4 strides, metrics over the last 2 (the default's 12 would cost a
// minute in the sanitized build).
TEST(SimbodyLibraries, WalkMetricsAgree) { expectSameMetrics({"mode=walk", "sim.cycles=4", "sim.eval_cycles=2"}); }
