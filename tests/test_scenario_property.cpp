// A property of the program (issue 25, item 18): a scenario drawn at random
// inside every key's declared range or choices (biomech/scenario_keys.cpp)
// never crashes, hangs or leaves a half-written directory. `mrknee simulate`
// of it exits 0 with finite metrics, 2 with a message naming a key and nothing
// written, or 3 with a run directory whose metrics.json says "complete": false.
//
// Each draw sets a few keys at random over the bench or the walk, shortened
// (one bench cycle, two strides), and is a function of (seed, index) alone.
// The suite draws a few; CI's fuzzing stage (.ci/sanitize fuzz) many more,
// under the sanitizers:
//   MRKNEE_PROPERTY_DRAWS   how many (default 4: two bench, two walk)
//   MRKNEE_PROPERTY_SEED    the seed (default 1)
//   MRKNEE_PROPERTY_TIMEOUT_S  a run longer than this is a hang (default 300)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "base/random.h"
#include "biomech/scenario_keys.h"
#include "program_run.h"

namespace fs = std::filesystem;
using mrknee::biomech::KeyDef;
using mrknee::biomech::KeyKind;
using mrknee::testing::runProgram;
using mrknee::testing::slurp;

namespace {

long envOr(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

// Keys a draw leaves alone: the mode and the run's length (set per draw), the
// name, free text (file names and colours have no declared range) and the
// render.* keys, which simulate does not read.
bool drawable(const KeyDef& d) {
  if (d.key == "mode" || d.key == "sim.cycles" || d.key == "sim.eval_cycles") return false;
  if (d.key.rfind("render.", 0) == 0) return false;
  return !(d.kind == KeyKind::Text && d.choices.empty());
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// A value inside the key's declared range. A positive range over more than two
// decades is drawn log-uniformly (a stiffness of 1e3 to 1e9 N/m is as often 1e4
// as 1e8) and now and then at its ends.
std::string drawValue(const KeyDef& d, std::mt19937_64& g) {
  const double lo = std::max(d.min, -1e9), hi = std::min(d.max, 1e9);
  auto real = [&](double a, double b) {
    const double u = mrknee::uniform01(g);
    if (u < 0.05) return a;
    if (u > 0.95) return b;
    const double a_pos = a > 0 ? a : b * 1e-6;
    if (b > 0 && b > 100 * a_pos && a >= 0) return std::exp(mrknee::drawUniform(g, std::log(a_pos), std::log(b)));
    return mrknee::drawUniform(g, a, b);
  };
  switch (d.kind) {
    case KeyKind::Real:
      return number(real(lo, hi));
    case KeyKind::Int: {
      const double span = std::min(hi - lo, 1e6);
      return std::to_string(static_cast<long long>(lo) +
                            static_cast<long long>(mrknee::drawChoice(g, static_cast<size_t>(span) + 1)));
    }
    case KeyKind::Bool:
      return mrknee::drawChoice(g, 2) ? "true" : "false";
    case KeyKind::Text:
      return d.choices[mrknee::drawChoice(g, d.choices.size())];
    case KeyKind::Vec2:
      if (mrknee::drawChoice(g, 2)) return "[]";
      return "[" + number(mrknee::drawUniform(g, lo, hi)) + ", " + number(mrknee::drawUniform(g, lo, hi)) + "]";
    case KeyKind::Vec3:
      return "[" + number(real(lo, hi)) + ", " + number(real(lo, hi)) + ", " + number(real(lo, hi)) + "]";
  }
  return "";
}

struct Draw {
  std::vector<std::string> sets;  // key=value
  std::string args() const {
    std::string a;
    for (const auto& s : sets) a += " --set '" + s + "'";
    return a;
  }
};

// Draw `index`: even ones on the bench (one cycle), odd ones walking (two
// strides, the second evaluated), three keys each.
Draw drawScenario(std::uint64_t seed, std::uint64_t index) {
  std::vector<const KeyDef*> keys;
  for (const KeyDef& d : mrknee::biomech::scenarioKeys())
    if (drawable(d)) keys.push_back(&d);
  std::mt19937_64 g = mrknee::conditionRng(seed, index);
  Draw draw;
  if (index % 2)
    draw.sets = {"mode=walk", "sim.cycles=2", "sim.eval_cycles=1"};
  else
    draw.sets = {"sim.cycles=1", "sim.eval_cycles=1"};
  for (int k = 0; k < 3; ++k) {
    const KeyDef& d = *keys[mrknee::drawChoice(g, keys.size())];
    draw.sets.push_back(d.key + "=" + drawValue(d, g));
  }
  return draw;
}

// Every number in a JSON document is finite (NaN and infinity are written as null).
void expectFinite(const nlohmann::json& j, const std::string& where, const std::string& context) {
  if (j.is_null()) ADD_FAILURE() << where << " is null (not finite) " << context;
  if (j.is_number()) EXPECT_TRUE(std::isfinite(j.get<double>())) << where << " " << context;
  if (j.is_object())
    for (const auto& [k, v] : j.items()) expectFinite(v, where + "." + k, context);
  if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i) expectFinite(j[i], where + "[" + std::to_string(i) + "]", context);
}

// Whether the message names a key of the table ("key K:").
bool namesAKey(const std::string& message) {
  for (const KeyDef& d : mrknee::biomech::scenarioKeys())
    if (message.find("key " + d.key + ":") != std::string::npos) return true;
  return false;
}

TEST(ScenarioProperty, RandomScenariosInsideTheKeyRangesExitCleanly) {
  const long draws = envOr("MRKNEE_PROPERTY_DRAWS", 4), seed = envOr("MRKNEE_PROPERTY_SEED", 1);
  const long timeout_s = envOr("MRKNEE_PROPERTY_TIMEOUT_S", 300);
  const fs::path parent = fs::temp_directory_path() / ("mrknee-property-" + std::to_string(::getpid()));
  // No pictures (a gnuplot process per run, and not part of the property); test_run_plots.cpp turns them on
  // for the whole binary.
  const char* plots = std::getenv("MRKNEE_NO_PLOTS");
  const std::string saved = plots ? plots : "";
  ::setenv("MRKNEE_NO_PLOTS", "1", 1);
  int exits[4] = {0, 0, 0, 0};
  for (long i = 0; i < draws; ++i) {
    fs::remove_all(parent);
    fs::create_directories(parent);
    const fs::path out = parent / "run";
    const Draw d = drawScenario(static_cast<std::uint64_t>(seed), static_cast<std::uint64_t>(i));
    const std::string context = "(draw " + std::to_string(i) + " of seed " + std::to_string(seed) +
                                ": mrknee simulate" + d.args() + ")";
    // timeout(1) from coreutils: 124 when it had to stop the run, 137 when it killed it.
    const auto r = runProgram("simulate --quiet" + d.args() + " --out " + out.string(), timeout_s);
    ASSERT_TRUE(r.status == 0 || r.status == 2 || r.status == 3)
        << "exit status " << r.status << (r.status == 124 || r.status == 137 ? " (a hang: stopped by the timeout)" : "")
        << " " << context << "\n" << r.output;
    ++exits[r.status == 0 ? 0 : r.status == 2 ? 1 : 2];
    // Nothing half-written beside the run: no hidden sibling left behind.
    for (const auto& e : fs::directory_iterator(parent))
      EXPECT_EQ(e.path().filename(), "run") << "left behind: " << e.path() << " " << context;
    if (r.status == 2) {
      EXPECT_TRUE(namesAKey(r.output)) << "the message names no key " << context << "\n" << r.output;
      EXPECT_FALSE(fs::exists(out)) << "written although refused " << context;
      continue;
    }
    ASSERT_TRUE(fs::exists(out / "metrics.json")) << context << "\n" << r.output;
    for (const char* f : {"scenario.yaml", "timeseries.csv", "run.json"}) EXPECT_TRUE(fs::exists(out / f)) << f << context;
    const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
    if (r.status == 3) {
      EXPECT_FALSE(m.value("complete", true)) << context;
      continue;
    }
    EXPECT_TRUE(m.value("complete", false)) << context;
    expectFinite(m, "metrics.json", context);
  }
  fs::remove_all(parent);
  if (plots) ::setenv("MRKNEE_NO_PLOTS", saved.c_str(), 1);
  else ::unsetenv("MRKNEE_NO_PLOTS");
  std::cout << "scenario property: " << draws << " draws (seed " << seed << "): " << exits[0] << " ran, " << exits[1]
            << " refused naming a key, " << exits[2] << " failed as simulations\n";
}

}  // namespace
